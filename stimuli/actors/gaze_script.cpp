#include "stimuli/actors/gaze_script.h"

#include <algorithm>
#include <cmath>

namespace facestudy::actors {

namespace {

constexpr double kDeg = M_PI / 180;

Eigen::Vector3d Direction(double yaw_deg, double pitch_deg) {
  const double y = yaw_deg * kDeg, p = pitch_deg * kDeg;
  return {std::sin(y) * std::cos(p), std::sin(p), std::cos(y) * std::cos(p)};
}

// Minimum jerk: position share at time share u in [0, 1].
double MinJerk(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10 - 15 * u + 6 * u * u);
}

}  // namespace

double SaccadeDurationS(double amplitude_deg) {
  return 0.025 + 0.0027 * std::abs(amplitude_deg);
}

std::vector<std::array<double, 4>> ScriptedGaze(const std::vector<Eigen::Matrix3d>& head,
                                                double rate_hz, Random& rng) {
  const size_t F = head.size();
  // The world gaze (yaw, pitch) per frame: fixations, and saccades between them.
  std::vector<Eigen::Vector2d> world(F, Eigen::Vector2d::Zero());
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  double t = rng.Uniform(0.25, 0.8);  // the first fixation, on the camera
  size_t f = 0;
  auto fill_until = [&](double until, const auto& at) {
    for (; f < F && f / rate_hz < until; ++f) world[f] = at(f / rate_hz);
  };
  fill_until(t, [&](double) { return from; });
  while (f < F) {
    const Eigen::Vector2d to(rng.Uniform(-12, 12), rng.Uniform(-8, 8));
    const double d = SaccadeDurationS((to - from).norm()), start = t;
    fill_until(t + d, [&](double s) {
      return Eigen::Vector2d(from + (to - from) * MinJerk((s - start) / d));
    });
    t += d;
    const double hold = rng.Uniform(0.25, 0.8);
    fill_until(t + hold, [&](double) { return to; });
    t += hold, from = to;
  }
  std::vector<std::array<double, 4>> out(F);
  for (size_t k = 0; k < F; ++k) {
    const Eigen::Vector3d e = head[k].transpose() * Direction(world[k].x(), world[k].y());
    const double yaw = std::atan2(e.x(), e.z()) / kDeg;
    const double pitch = std::asin(std::clamp(e.y(), -1.0, 1.0)) / kDeg;
    out[k] = {yaw, pitch, yaw, pitch};
  }
  return out;
}

}  // namespace facestudy::actors
