#pragma once
// The procedural face both virtual actors are made of: a surface over normalised face
// coordinates (s, t), s in [-1, 1] from the face's right to its left edge as the viewer
// sees it (viewer's left to right), t in [-1, 1] from chin to the top of the forehead.
// An Identity sets the proportions, so the scan actor and the mocap actor are two
// different people with the same anatomy.

#include <Eigen/Core>

namespace facestudy::actors {

struct Identity {
  double half_width_mm = 71.0;   // ear to ear / 2
  double half_height_mm = 96.0;  // chin to upper forehead / 2
  double depth_mm = 78.0;        // how far the face front stands before the ears
  double nose_mm = 22.0;         // nose tip height above the cheeks
  double chin_narrowing = 0.22;  // relative narrowing of the face towards the chin
  double brow_ridge_mm = 4.0;
  double cheek_mm = 5.0;
  double lip_mm = 4.0;
  double eye_socket_mm = 7.0;
};

// Landmarks of the face in (s, t).
inline constexpr double kMouthT = -0.46;         // lip parting line
inline constexpr double kMouthHalfWidth = 0.30;  // mouth corners at s = +-0.30
inline constexpr double kEyeS = 0.38, kEyeT = 0.27;

// Surface point (mm, model frame: x to the viewer's right, y up, z towards the viewer)
// of normalised coordinates (s, t) for `id`.
Eigen::Vector3d FacePoint(const Identity& id, double s, double t);

// Which side of the lip parting line a point belongs to: 1 upper lip, 0 lower lip,
// values between for points off the mouth (a smooth step in t).
double UpperLipWeight(double s, double t);

}  // namespace facestudy::actors
