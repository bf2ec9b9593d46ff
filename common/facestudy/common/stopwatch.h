#pragma once
// Seconds since a point of the steady clock: the one helper every stage's timing uses.

#include <chrono>

namespace facestudy {

using SteadyTime = std::chrono::steady_clock::time_point;

// Seconds (s) from `t` to now on std::chrono::steady_clock.
inline double SecondsSince(SteadyTime t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace facestudy
