#include "stimuli/actors/face_shape.h"

#include <algorithm>
#include <cmath>

namespace facestudy::actors {

namespace {
double Bump(double s, double t, double cs, double ct, double rs, double rt) {
  const double a = (s - cs) / rs, b = (t - ct) / rt;
  return std::exp(-(a * a + b * b));
}
double SmoothStep(double e0, double e1, double x) {
  const double u = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return u * u * (3 - 2 * u);
}
}  // namespace

Eigen::Vector3d FacePoint(const Identity& id, double s, double t) {
  const double below = std::max(0.0, -t), above = std::max(0.0, t);
  const double width = 1.0 - id.chin_narrowing * std::pow(below, 1.5) - 0.08 * above * above;
  const double x = id.half_width_mm * s * width;
  const double y = id.half_height_mm * t;
  // Ear-to-ear curvature and a rounder forehead top and chin.
  double z = id.depth_mm * (std::sqrt(std::max(0.0, 1.0 - 0.92 * s * s)) - 1.0);
  z -= 18.0 * std::pow(std::max(0.0, t - 0.55), 2) + 20.0 * std::pow(std::max(0.0, -t - 0.7), 2);
  const double as = std::abs(s);
  // Nose: a ridge from the bridge to the tip, the alae beside the tip.
  const double ridge = SmoothStep(0.34, -0.12, t) * (1.0 - SmoothStep(-0.12, -0.24, t));
  z += id.nose_mm * ridge * std::exp(-std::pow(s / (0.07 + 0.05 * SmoothStep(0.3, -0.15, t)), 2));
  z += 0.35 * id.nose_mm * Bump(as, t, 0.11, -0.17, 0.06, 0.05);
  // Brow ridge, eye sockets, cheeks, lips, chin.
  z += id.brow_ridge_mm * Bump(as, t, 0.36, 0.43, 0.28, 0.07);
  z -= id.eye_socket_mm * Bump(as, t, kEyeS, kEyeT, 0.14, 0.09);
  z += id.cheek_mm * Bump(as, t, 0.44, -0.08, 0.2, 0.16);
  z += id.lip_mm * Bump(s, t, 0.0, kMouthT + 0.05, 0.26, 0.05);
  z += id.lip_mm * Bump(s, t, 0.0, kMouthT - 0.07, 0.24, 0.06);
  z -= 2.5 * Bump(s, t, 0.0, kMouthT - 0.2, 0.22, 0.06);  // mentolabial sulcus
  z += 4.0 * Bump(s, t, 0.0, -0.84, 0.22, 0.1);           // chin
  return {x, y, z};
}

double UpperLipWeight(double s, double t) {
  (void)s;
  return 1.0 / (1.0 + std::exp(-(t - kMouthT) / 0.015));
}

}  // namespace facestudy::actors
