#include "stimuli/metrics/stimulus_metrics.h"

#include <algorithm>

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

}  // namespace facestudy::metrics
