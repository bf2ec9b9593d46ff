#pragma once
// What the benchmark programs share: the clock and the median of repeated timings.

#include <algorithm>
#include <chrono>
#include <vector>

namespace facestudy::bench {

using Clock = std::chrono::steady_clock;

// The median (upper middle for an even count) of `v`, which must not be empty.
inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace facestudy::bench
