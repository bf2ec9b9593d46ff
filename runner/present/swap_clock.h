#pragma once
// When a swap really happened: GLX_OML_sync_control's UST/MSC where the X server's GLX
// driver offers it (the time of the vertical blank that showed the frame, and the count
// of refreshes since an arbitrary start), else nothing, and the presenter falls back to
// glFinish plus the steady clock. Kept apart from the presenter's OpenGL 3.3 core
// header, which cannot share a translation unit with GL/glx.h.

#include <chrono>
#include <cstdint>
#include <memory>

struct GLFWwindow;

namespace facestudy::present {

class SwapClock {
 public:
  // The OML clock of `window`'s GLX drawable, or null when the extension is missing (as
  // under Xvfb) or the window is not an X11/GLX one.
  static std::unique_ptr<SwapClock> ForWindow(GLFWwindow* window);
  virtual ~SwapClock() = default;
  // Waits until every swap issued so far has completed; gives the completion time on
  // the steady clock (CLOCK_MONOTONIC) and the MSC. False when the driver fails to say.
  virtual bool WaitForSwaps(std::chrono::steady_clock::time_point* when, int64_t* msc) = 0;
};

}  // namespace facestudy::present
