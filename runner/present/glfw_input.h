#pragma once
// The window's input as the session logic takes it (runner/input/keys.h): GLFW's key codes
// translated to key names, typed characters, and left-button presses at the cursor mapped
// into the text screen's pixels (pair_layout.h TextPoint), each timestamped in its
// callback on the steady clock.

#include "runner/input/keys.h"

struct GLFWwindow;

namespace facestudy::present {

// Sets `window`'s key, character and mouse-button callbacks to fill `queue` (through the
// window's user pointer, which they own from then on).
void InstallInputCallbacks(GLFWwindow* window, input::InputQueue* queue);

}  // namespace facestudy::present
