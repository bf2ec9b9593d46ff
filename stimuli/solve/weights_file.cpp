#include "stimuli/solve/weights_file.h"

#include <cstdio>

#include "facestudy/common/atomic_output.h"

namespace facestudy::solve {

std::string SerializeWeightsCsv(const Decomposition& d, double rate_hz) {
  std::string o = "frame,time_s";
  for (const auto& l : d.labels) o += "," + l;
  o += ",residual_mm\n";
  char buf[64];
  for (Eigen::Index f = 0; f < d.weights.cols(); ++f) {
    std::snprintf(buf, sizeof buf, "%ld,%.6f", static_cast<long>(f), f / rate_hz);
    o += buf;
    for (Eigen::Index k = 0; k < d.weights.rows(); ++k) {
      std::snprintf(buf, sizeof buf, ",%.6f", d.weights(k, f));
      o += buf;
    }
    std::snprintf(buf, sizeof buf, ",%.4f\n", d.residual_mm[f]);
    o += buf;
  }
  return o;
}

void WriteWeightsCsv(const Decomposition& d, double rate_hz, const std::filesystem::path& path) {
  WriteFileAtomically(path, SerializeWeightsCsv(d, rate_hz));
}

std::string SerializeHeadPoseCsv(const std::vector<Eigen::Isometry3d>& poses, double rate_hz) {
  std::string o = "frame,time_s,qw,qx,qy,qz,tx_mm,ty_mm,tz_mm\n";
  char buf[256];
  for (size_t f = 0; f < poses.size(); ++f) {
    Eigen::Quaterniond q(poses[f].linear());
    if (q.w() < 0) q.coeffs() *= -1;
    const Eigen::Vector3d t = poses[f].translation();
    std::snprintf(buf, sizeof buf, "%zu,%.6f,%.8f,%.8f,%.8f,%.8f,%.4f,%.4f,%.4f\n", f, f / rate_hz,
                  q.w(), q.x(), q.y(), q.z(), t.x(), t.y(), t.z());
    o += buf;
  }
  return o;
}

void WriteHeadPoseCsv(const std::vector<Eigen::Isometry3d>& poses, double rate_hz,
                      const std::filesystem::path& path) {
  WriteFileAtomically(path, SerializeHeadPoseCsv(poses, rate_hz));
}

}  // namespace facestudy::solve
