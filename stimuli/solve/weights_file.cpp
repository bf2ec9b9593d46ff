#include "stimuli/solve/weights_file.h"

#include "facestudy/formats/weights_table.h"

namespace facestudy::solve {

namespace {

formats::WeightsTable TableOf(const Decomposition& d, double rate_hz) {
  formats::WeightsTable t;
  t.rate_hz = rate_hz;
  t.labels = d.labels;
  for (Eigen::Index f = 0; f < d.weights.cols(); ++f) {
    std::vector<double> w(static_cast<size_t>(d.weights.rows()));
    for (Eigen::Index k = 0; k < d.weights.rows(); ++k) w[static_cast<size_t>(k)] = d.weights(k, f);
    t.weights.push_back(std::move(w));
    t.residual_mm.push_back(d.residual_mm[f]);
  }
  return t;
}

formats::HeadPoseTable TableOf(const std::vector<Eigen::Isometry3d>& poses, double rate_hz) {
  formats::HeadPoseTable t;
  t.rate_hz = rate_hz;
  for (const auto& pose : poses) {
    Eigen::Quaterniond q(pose.linear());
    if (q.w() < 0) q.coeffs() *= -1;
    const Eigen::Vector3d x = pose.translation();
    t.poses.push_back({q.w(), q.x(), q.y(), q.z(), x.x(), x.y(), x.z()});
  }
  return t;
}

}  // namespace

void WriteWeightsCsv(const Decomposition& d, double rate_hz, const std::filesystem::path& path) {
  formats::WriteWeightsCsv(TableOf(d, rate_hz), path);
}

void WriteHeadPoseCsv(const std::vector<Eigen::Isometry3d>& poses, double rate_hz,
                      const std::filesystem::path& path) {
  formats::WriteHeadPoseCsv(TableOf(poses, rate_hz), path);
}

}  // namespace facestudy::solve
