#include "stimuli/retarget/eye_gaze.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>

namespace facestudy::retarget {

namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The unit direction of (yaw, pitch up).
Eigen::Vector3d Direction(double yaw, double pitch_up) {
  return {std::sin(yaw) * std::cos(pitch_up), std::sin(pitch_up),
          std::cos(yaw) * std::cos(pitch_up)};
}

}  // namespace

Eigen::Vector3d SphereCentre(const Eigen::Matrix3Xd& positions, const std::vector<int>& vertices) {
  // |p|^2 = 2 c . p + (r^2 - |c|^2): linear in c and the constant.
  Eigen::MatrixX4d a(static_cast<Eigen::Index>(vertices.size()), 4);
  Eigen::VectorXd b(a.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    const Eigen::Vector3d p = positions.col(vertices[static_cast<size_t>(i)]);
    a.row(i) << 2 * p.x(), 2 * p.y(), 2 * p.z(), 1;
    b[i] = p.squaredNorm();
  }
  return a.colPivHouseholderQr().solve(b).head<3>();
}

EyeRig EyeRigOf(const model::TriangleMesh& mesh) {
  EyeRig rig;
  if (mesh.face_parts.size() != static_cast<size_t>(mesh.face_count())) return rig;
  std::array<std::vector<bool>, 2> in_eye, in_sclera;
  for (int s = 0; s < 2; ++s)
    in_eye[s].assign(static_cast<size_t>(mesh.vertex_count()), false), in_sclera[s] = in_eye[s];
  for (int f = 0; f < mesh.face_count(); ++f) {
    const std::string& part =
        mesh.part_names[static_cast<size_t>(mesh.face_parts[static_cast<size_t>(f)])];
    if (part.rfind("eyeball", 0) != 0) continue;
    const int side = EndsWith(part, "_left") ? 0 : EndsWith(part, "_right") ? 1 : -1;
    if (side < 0) continue;
    for (int k = 0; k < 3; ++k) {
      in_eye[side][static_cast<size_t>(mesh.faces(k, f))] = true;
      if (part.find("sclera") != std::string::npos)
        in_sclera[side][static_cast<size_t>(mesh.faces(k, f))] = true;
    }
  }
  for (int s = 0; s < 2; ++s) {
    std::vector<int> sclera;
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      if (in_eye[s][static_cast<size_t>(v)]) rig.vertices[s].push_back(v);
      if (in_sclera[s][static_cast<size_t>(v)]) sclera.push_back(v);
    }
    const std::vector<int>& fit = sclera.size() >= 4 ? sclera : rig.vertices[s];
    if (fit.size() < 4) {
      rig.vertices[s].clear();
      continue;
    }
    rig.centre[s] = SphereCentre(mesh.vertices, fit).cast<float>();
  }
  if (!rig.valid()) rig = EyeRig{};
  return rig;
}

Eigen::Matrix3d GazeRotation(double yaw, double pitch) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(pitch, -Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

void RotateEyes(const EyeRig& rig, const Eigen::Vector4d& gaze, Eigen::Matrix3Xf& mesh) {
  for (int s = 0; s < 2; ++s) {
    const Eigen::Matrix3f r = GazeRotation(gaze[2 * s], gaze[2 * s + 1]).cast<float>();
    const Eigen::Vector3f& c = rig.centre[s];
    for (int v : rig.vertices[s]) mesh.col(v) = c + r * (mesh.col(v) - c);
  }
}

Eigen::Vector4d HeadGazeFromCamera(const Eigen::Vector4d& g, const Eigen::Matrix3d& head) {
  Eigen::Vector4d out;
  for (int s = 0; s < 2; ++s) {
    const Eigen::Vector3d d = head.transpose() * Direction(g[2 * s], -g[2 * s + 1]);
    out[2 * s] = std::atan2(d.x(), d.z());
    out[2 * s + 1] = std::asin(std::clamp(d.y(), -1.0, 1.0));
  }
  return out;
}

Eigen::Vector4d HeadGazeFromHead(const Eigen::Vector4d& g) {
  return {g[0], -g[1], g[2], -g[3]};
}

}  // namespace facestudy::retarget
