// How many pictures a frame of the motion blur draws (mesh_movie.h): by the screen motion
// of its vertices, and that motion measured through the camera.
#include "stimuli/stimulus_set/mesh_movie.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::stimulus_set {
namespace {

TEST(DrawsPerFrame, AsManyAsKeepThePicturesTwoPixelsApart) {
  EXPECT_EQ(DrawsPerFrame(0.0, 4, false), 1);
  EXPECT_EQ(DrawsPerFrame(kStillPx, 4, false), 1);
  EXPECT_EQ(DrawsPerFrame(1.01 * kStillPx, 4, false), 2);
  EXPECT_EQ(DrawsPerFrame(2 * kSpacingPx, 4, false), 2);
  EXPECT_EQ(DrawsPerFrame(2.01 * kSpacingPx, 4, false), 3);
  EXPECT_EQ(DrawsPerFrame(3 * kSpacingPx, 4, false), 3);
  EXPECT_EQ(DrawsPerFrame(3.01 * kSpacingPx, 4, false), 4);
  EXPECT_EQ(DrawsPerFrame(100.0, 4, false), 4);
  EXPECT_EQ(DrawsPerFrame(100.0, 2, false), 2);
  EXPECT_EQ(DrawsPerFrame(0.0, 1, false), 1);
  EXPECT_EQ(DrawsPerFrame(0.0, 4, true), 4);  // --every-subframe
}

// A point on the camera's target moved sideways by d mm moves d / (mm per pixel) pixels:
// the frame's height covers 2 distance tan(fov / 2).
TEST(ScreenMotionPx, ASidewaysStepOnTheTargetPlane) {
  const render::Camera cam = StimulusCamera();
  const double distance = (cam.eye - cam.target).norm();
  const double mm_per_px = 2 * distance * std::tan(cam.vertical_fov_deg * M_PI / 360) / 640;
  Eigen::Matrix3Xf a(3, 2), b(3, 2);
  a.col(0) = cam.target, a.col(1) = cam.target + Eigen::Vector3f(0, 20, 0);
  b = a;
  b(0, 1) += static_cast<float>(3 * mm_per_px);  // the second point, 3 pixels
  EXPECT_NEAR(ScreenMotionPx(a, b, cam, 480, 640), 3.0, 0.02);
  EXPECT_EQ(ScreenMotionPx(a, a, cam, 480, 640), 0.0);
}

}  // namespace
}  // namespace facestudy::stimulus_set
