#pragma once
// Eyes that move: each eyeball of a face model (its parts named eyeball*_left and
// eyeball*_right, as the ICT head's eyeball_sclera_left and eyeball_iris_left) rotated
// rigidly about its centre by a gaze angle, and a capture's gaze turned into the gaze the
// eyes have in the head.
//
// Frames and signs: the model frame (mm; x the viewer's right, which is the actor's own
// left, y up, z toward the camera). A gaze is 4 angles in radians, the capture's order:
// left eye yaw, left eye pitch, right eye yaw, right eye pitch, "left" the actor's own;
// yaw > 0 turns the eye toward +x (the actor's left), pitch > 0 up; (0, 0) looks along +z.
// Rotation: R = Ry(yaw) * R(-x)(pitch), as actors::GazeRotated.

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "stimuli/model/mesh.h"

namespace facestudy::retarget {

// The centre (mm) of the sphere fitted by least squares to `positions` (3 x V) at
// `vertices` (at least 4, not coplanar).
Eigen::Vector3d SphereCentre(const Eigen::Matrix3Xd& positions, const std::vector<int>& vertices);

struct EyeRig {
  // Per eye, 0 the actor's left (parts *_left), 1 the right: the vertices of its eyeball
  // parts and the centre of its sclera (or of all its eyeball vertices without one).
  std::array<std::vector<int>, 2> vertices;
  std::array<Eigen::Vector3f, 2> centre{Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  // Both eyes found.
  bool valid() const { return !vertices[0].empty() && !vertices[1].empty(); }
};

// The eye rig of `mesh` (its neutral, 3 x V mm): empty (not valid) for a mesh without
// named eyeball parts of both sides.
EyeRig EyeRigOf(const model::TriangleMesh& mesh);

// R(yaw, pitch) of the header.
Eigen::Matrix3d GazeRotation(double yaw_rad, double pitch_rad);

// `mesh` (3 x V, the model frame, the rig's vertex order) with each eyeball rotated about
// its centre by `gaze` (4, radians, the header's order and signs).
void RotateEyes(const EyeRig& rig, const Eigen::Vector4d& gaze, Eigen::Matrix3Xf& mesh);

// The gaze in the head (the header's convention) of a gaze measured in the camera's frame
// (the face frame of a frontal head, yaw > 0 toward the actor's left, pitch > 0 DOWN, as
// capture takes hold it), with the head rotated by `head` (face frame, from the frontal
// pose): each eye's direction rotated by head^-1.
Eigen::Vector4d HeadGazeFromCamera(const Eigen::Vector4d& camera_gaze, const Eigen::Matrix3d& head);

// The same for a gaze already in the head (ARKit's), only pitch's sign changed (down to up).
Eigen::Vector4d HeadGazeFromHead(const Eigen::Vector4d& head_gaze);

}  // namespace facestudy::retarget
