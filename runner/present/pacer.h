#pragma once
// Swaps at the protocol's refresh rate. With vsync the swap itself waits for the refresh;
// without (paced mode) each swap waits for its deadline on the steady clock, handling
// events (and so timestamping keys) while it waits.

#include "runner/present/display.h"
#include "runner/present/swap_clock.h"

namespace facestudy::present {

class Pacer {
 public:
  // period_s: the protocol's refresh period, s.
  Pacer(Display& display, bool vsync, double period_s)
      : display_(display),
        vsync_(vsync),
        period_(
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s))) {}

  SwapTime Swap() {
    if (!vsync_) {
      next_ = NextPacedDeadline(next_, period_, Clock::now());
      display_.WaitEventsUntil(next_);
    }
    const auto t0 = Clock::now();
    const SwapTime t = display_.Swap();
    swap_call_s_ = std::chrono::duration<double>(Clock::now() - t0).count();
    return t;
  }
  // The next deadline counts from now (at a trial's start).
  void Restart() { next_ = Clock::now(); }
  bool vsync() const { return vsync_; }
  double period_s() const { return std::chrono::duration<double>(period_).count(); }
  // How long the last swap call took, s (paced: the driver's work).
  double swap_call_s() const { return swap_call_s_; }

 private:
  Display& display_;
  bool vsync_;
  Clock::duration period_;
  Clock::time_point next_ = Clock::now();
  double swap_call_s_ = 0;
};

}  // namespace facestudy::present
