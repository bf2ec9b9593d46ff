#pragma once
// Rigid alignment of point sets by the SVD method of Arun, Huang & Blostein (1987):
// the rotation and translation (no scale) that best map one set onto another in the
// least-squares sense, with reflections rejected (Umeyama's correction).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace facestudy::mocap {

// R, t minimising sum_i |R * from_i + t - to_i|^2, for 3 x N point sets (N >= 3, same
// order, mm). `from` and `to` must not be collinear (check with IsCollinear first).
Eigen::Isometry3d ArunAlign(const Eigen::Matrix3Xd& from, const Eigen::Matrix3Xd& to);

// True when the points of the 3 x N set lie (nearly) on a line or fewer than 3 are given:
// the second singular value of the centred set below `relative` x the first.
bool IsCollinear(const Eigen::Matrix3Xd& points, double relative = 1e-3);

}  // namespace facestudy::mocap
