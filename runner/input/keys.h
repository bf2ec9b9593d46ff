#pragma once
// Key input as the session logic sees it: timestamped key presses by name, and typed
// characters, queued by the display's event handling. Key codes of the window system are
// translated at that boundary (runner/present/glfw_display.cpp), so the trial loop,
// the text screens and the protocol's [keys] never see them.
//
// Key names: LEFT, RIGHT, UP, DOWN, SPACE, ENTER (either Enter key), ESCAPE, BACKSPACE,
// A-Z, 0-9 (a digit of either the main row or the keypad).

#include <chrono>
#include <deque>
#include <string>

namespace facestudy::input {

using Clock = std::chrono::steady_clock;

struct KeyEvent {
  std::string key;  // a key name; empty: no key
  Clock::time_point time;
};

// Whether `name` is a key name a protocol may use.
bool IsKeyName(const std::string& name);

// A press of the mouse's left button: where, in the text screen's pixels (0..kTextWidth,
// 0..kTextHeight from its top-left; outside it: negative or beyond), and when.
struct Click {
  double x = 0, y = 0;
  Clock::time_point time;
};

// Key presses, typed characters and clicks in arrival order.
struct InputQueue {
  std::deque<KeyEvent> keys;
  std::deque<unsigned> chars;  // Unicode code points
  std::deque<Click> clicks;
};

}  // namespace facestudy::input
