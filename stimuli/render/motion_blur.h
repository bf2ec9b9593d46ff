#pragma once
// Motion blur as the paper's movies have it: each movie frame is the rounded average of
// its N rendered sub-frames (at 120 Hz capture and 30 fps, N = 4), a box filter over the
// frame's exposure.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace facestudy::render {

class MotionBlur {
 public:
  // bytes: the size of one image (W x H x 3 for RGB); subframes: N >= 1.
  MotionBlur(size_t bytes, int subframes) : sum_(bytes, 0), frame_(bytes, 0), n_(subframes) {
    // The rounded mean of every possible sum, looked up: a division per byte cost 3 % of
    // the stimulus set's CPU time.
    const unsigned half = static_cast<unsigned>(n_) / 2, n = static_cast<unsigned>(n_);
    mean_.resize(255 * n + 1);
    for (unsigned s = 0; s < mean_.size(); ++s) mean_[s] = static_cast<uint8_t>((s + half) / n);
  }

  // Adds the next sub-frame; true when it completed a movie frame, which frame() then holds.
  bool Add(const std::vector<uint8_t>& image) {
    for (size_t i = 0; i < sum_.size(); ++i) sum_[i] += image[i];
    if (++added_ < n_) return false;
    for (size_t i = 0; i < sum_.size(); ++i) frame_[i] = mean_[sum_[i]];
    std::fill(sum_.begin(), sum_.end(), 0);
    added_ = 0;
    return true;
  }
  const std::vector<uint8_t>& frame() const { return frame_; }

 private:
  std::vector<uint16_t> sum_;  // up to 257 sub-frames of 255
  std::vector<uint8_t> frame_;
  std::vector<uint8_t> mean_;  // (s + n / 2) / n for every sum s of n bytes
  int n_, added_ = 0;
};

}  // namespace facestudy::render
