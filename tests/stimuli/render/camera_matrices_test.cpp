// The camera's matrices against what gluLookAt and gluPerspective give.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "stimuli/render/camera_matrices.h"

namespace facestudy::render {
namespace {

TEST(CameraMatrices, LookAtPutsTheEyeAtTheOriginAndTheTargetOnMinusZ) {
  const Eigen::Vector3f eye(10, 20, 300), target(10, 20, 0);
  const Eigen::Matrix4f v = LookAt(eye, target, Eigen::Vector3f::UnitY());
  EXPECT_TRUE((v * eye.homogeneous()).isApprox(Eigen::Vector4f(0, 0, 0, 1)));
  EXPECT_TRUE((v * target.homogeneous()).isApprox(Eigen::Vector4f(0, 0, -300, 1)));
  // A point above the target stays above: +y in view.
  EXPECT_GT((v * Eigen::Vector4f(10, 30, 0, 1)).y(), 0);
  const Eigen::Matrix3f r = v.topLeftCorner<3, 3>();
  EXPECT_TRUE(r.isUnitary(1e-6f));
}

TEST(CameraMatrices, PerspectiveMapsNearAndFarToTheClipRange) {
  const float n = 100, f = 2000;
  const Eigen::Matrix4f p = Perspective(16, 0.75f, n, f);
  auto ndc_z = [&](float z) {
    const Eigen::Vector4f c = p * Eigen::Vector4f(0, 0, -z, 1);
    return c.z() / c.w();
  };
  EXPECT_NEAR(ndc_z(n), -1, 1e-5);
  EXPECT_NEAR(ndc_z(f), 1, 1e-5);
  // The top of the field of view at distance d is tan(8 deg) d above the axis: NDC y = 1.
  const float d = 500, y = std::tan(8.0f * static_cast<float>(M_PI) / 180) * d;
  const Eigen::Vector4f top = p * Eigen::Vector4f(0, y, -d, 1);
  EXPECT_NEAR(top.y() / top.w(), 1, 1e-5);
  const Eigen::Vector4f right = p * Eigen::Vector4f(y * 0.75f, 0, -d, 1);
  EXPECT_NEAR(right.x() / right.w(), 1, 1e-5);
}

}  // namespace
}  // namespace facestudy::render
