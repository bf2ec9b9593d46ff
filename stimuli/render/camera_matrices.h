#pragma once
// The camera's matrices, as OpenGL's gluLookAt and gluPerspective define them: 4 x 4,
// column vectors, right-handed view frame looking down -z, clip space z in -1..1.

#include <Eigen/Core>

namespace facestudy::render {

// World (model frame, mm) -> view frame: `eye` at the origin, `target` on -z, `up` in
// the y-z half-plane of +y.
Eigen::Matrix4f LookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                       const Eigen::Vector3f& up);

// View frame -> clip space: vertical field of view fovy_deg (degrees), aspect = width /
// height, near and far distances n < f (same unit as the view frame).
Eigen::Matrix4f Perspective(float fovy_deg, float aspect, float n, float f);

}  // namespace facestudy::render
