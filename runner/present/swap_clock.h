#pragma once
// When a swap really happened: GLX_OML_sync_control's UST/MSC where the X server's GLX
// driver offers it (the time of the vertical blank that showed the frame, and the count
// of refreshes since an arbitrary start), else nothing, and the presenter falls back to
// glFinish plus the steady clock. Kept apart from the presenter's OpenGL 3.3 core
// header, which cannot share a translation unit with GL/glx.h.

#include <chrono>
#include <cmath>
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

// Paced mode (no vsync): the deadline of the next swap, one period after the last
// deadline, or `now` when the presenter has fallen more than a period behind.
inline std::chrono::steady_clock::time_point NextPacedDeadline(
    std::chrono::steady_clock::time_point last, std::chrono::steady_clock::duration period,
    std::chrono::steady_clock::time_point now) {
  const auto next = last + period;
  return next < now - period ? now : next;
}

// Refreshes dropped over one swap-to-swap interval of `dt_s` seconds when the driver gives
// no MSC: an interval over 1.5 periods drops round(dt / period) - 1.
inline int DroppedByInterval(double dt_s, double period_s) {
  return dt_s > 1.5 * period_s ? static_cast<int>(std::lround(dt_s / period_s)) - 1 : 0;
}

}  // namespace facestudy::present
