#include "stimuli/render/camera_matrices.h"

#include <Eigen/Geometry>
#include <cmath>

namespace facestudy::render {

Eigen::Matrix4f LookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                       const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = (target - eye).normalized(), s = f.cross(up).normalized(),
                        u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose(), m.block<1, 3>(1, 0) = u.transpose(),
                   m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye), m(1, 3) = -u.dot(eye), m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f Perspective(float fovy_deg, float aspect, float n, float f) {
  const float t = 1.0f / std::tan(fovy_deg * static_cast<float>(M_PI) / 360.0f);
  Eigen::Matrix4f p = Eigen::Matrix4f::Zero();
  p(0, 0) = t / aspect, p(1, 1) = t, p(2, 2) = (f + n) / (n - f), p(2, 3) = 2 * f * n / (n - f),
       p(3, 2) = -1;
  return p;
}

}  // namespace facestudy::render
