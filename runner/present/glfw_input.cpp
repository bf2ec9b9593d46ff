#include "runner/present/glfw_input.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <string>

#include "runner/present/pair_layout.h"

namespace facestudy::present {

namespace {

using Clock = input::Clock;

// GLFW's key code as a key name (runner/input/keys.h), "" for a key no session uses.
std::string KeyName(int key) {
  switch (key) {
    case GLFW_KEY_LEFT:
      return "LEFT";
    case GLFW_KEY_RIGHT:
      return "RIGHT";
    case GLFW_KEY_UP:
      return "UP";
    case GLFW_KEY_DOWN:
      return "DOWN";
    case GLFW_KEY_SPACE:
      return "SPACE";
    case GLFW_KEY_ENTER:
    case GLFW_KEY_KP_ENTER:
      return "ENTER";
    case GLFW_KEY_ESCAPE:
      return "ESCAPE";
    case GLFW_KEY_BACKSPACE:
      return "BACKSPACE";
    default:
      break;
  }
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return std::string(1, char('A' + key - GLFW_KEY_A));
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return std::string(1, char('0' + key - GLFW_KEY_0));
  if (key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_9)
    return std::string(1, char('0' + key - GLFW_KEY_KP_0));
  return "";
}

// Context travels through the GLFW window's user pointer, not a global.
void OnKey(GLFWwindow* w, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  const std::string name = KeyName(key);
  if (!name.empty())
    static_cast<input::InputQueue*>(glfwGetWindowUserPointer(w))
        ->keys.push_back({name, Clock::now()});
}
void OnChar(GLFWwindow* w, unsigned c) {
  static_cast<input::InputQueue*>(glfwGetWindowUserPointer(w))->chars.push_back(c);
}
// A left-button press, at the cursor, in the text screen's pixels.
void OnMouseButton(GLFWwindow* w, int button, int action, int) {
  if (button != GLFW_MOUSE_BUTTON_LEFT || action != GLFW_PRESS) return;
  double cx = 0, cy = 0;
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetCursorPos(w, &cx, &cy);
  glfwGetWindowSize(w, &ww, &wh);
  glfwGetFramebufferSize(w, &fw, &fh);
  input::Click c{0, 0, Clock::now()};
  TextPoint(fw, fh, cx * fw / std::max(ww, 1), cy * fh / std::max(wh, 1), &c.x, &c.y);
  static_cast<input::InputQueue*>(glfwGetWindowUserPointer(w))->clicks.push_back(c);
}

}  // namespace

void InstallInputCallbacks(GLFWwindow* window, input::InputQueue* queue) {
  glfwSetWindowUserPointer(window, queue);
  glfwSetKeyCallback(window, OnKey);
  glfwSetCharCallback(window, OnChar);
  glfwSetMouseButtonCallback(window, OnMouseButton);
}

}  // namespace facestudy::present
