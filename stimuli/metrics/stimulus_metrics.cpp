#include "stimuli/metrics/stimulus_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace facestudy::metrics {

double HeadSpeedMmPerS(const std::vector<Eigen::Isometry3d>& motion, double rate_hz, int smooth) {
  const int n = static_cast<int>(motion.size());
  if (n < 2) return 0.0;
  std::vector<Eigen::Vector3d> p(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    int c = 0;
    for (int j = std::max(0, i - smooth); j <= std::min(n - 1, i + smooth); ++j)
      s += motion[j].translation(), ++c;
    p[i] = s / c;
  }
  double length = 0;
  for (int i = 1; i < n; ++i) length += (p[i] - p[i - 1]).norm();
  return length / (n / rate_hz);
}

void MeshDifference::Add(const Eigen::Matrix3Xf& a, const Eigen::Matrix3Xf& b) {
  sum_ += (a - b).colwise().norm().mean();
  ++steps_;
}

double FaceCoverage(const std::vector<uint8_t>& rgb, const Eigen::Vector3f& bg) {
  long n = 0;
  const int b[3] = {int(std::lround(bg.x() * 255)), int(std::lround(bg.y() * 255)),
                    int(std::lround(bg.z() * 255))};
  for (size_t i = 0; i < rgb.size(); i += 3)
    n += std::abs(rgb[i] - b[0]) + std::abs(rgb[i + 1] - b[1]) + std::abs(rgb[i + 2] - b[2]) > 6;
  return static_cast<double>(n) / static_cast<double>(rgb.size() / 3);
}

bool TouchesFrameBorder(const std::vector<uint8_t>& rgb, int w, int h, const Eigen::Vector3f& bg) {
  const int b[3] = {int(std::lround(bg.x() * 255)), int(std::lround(bg.y() * 255)),
                    int(std::lround(bg.z() * 255))};
  auto off = [&](int x, int y) {
    const size_t i = (static_cast<size_t>(y) * w + x) * 3;
    return std::abs(rgb[i] - b[0]) + std::abs(rgb[i + 1] - b[1]) + std::abs(rgb[i + 2] - b[2]) > 24;
  };
  for (int x = 0; x < w; ++x)
    if (off(x, 0) || off(x, h - 1)) return true;
  for (int y = 0; y < h; ++y)
    if (off(0, y) || off(w - 1, y)) return true;
  return false;
}

}  // namespace facestudy::metrics
