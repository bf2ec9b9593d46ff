// The built-in takes' gaze: saccades on the main sequence (300 to 500 deg/s at 10 to 20
// degrees), fixations that hold, the first on the camera, and eyes that turn back while
// the head turns (the gaze follows the world target).
#include "stimuli/actors/gaze_script.h"

#include <gtest/gtest.h>

#include <cmath>

namespace facestudy::actors {
namespace {

constexpr double kRate = 120;

std::vector<Eigen::Matrix3d> StillHead(size_t frames) {
  return std::vector<Eigen::Matrix3d>(frames, Eigen::Matrix3d::Identity());
}

TEST(GazeScript, TheMainSequenceGivesHumanPeakVelocities) {
  for (double a : {10.0, 15.0, 20.0}) {
    const double peak = 1.875 * a / SaccadeDurationS(a);
    EXPECT_GE(peak, 300) << a;
    EXPECT_LE(peak, 500) << a;
  }
}

TEST(GazeScript, FixationsHoldAndSaccadesAreOnTheMainSequence) {
  Random rng(5);
  const auto g = ScriptedGaze(StillHead(10 * 120), kRate, rng);
  ASSERT_EQ(g.size(), 1200u);
  EXPECT_EQ(g[0][0], 0.0);  // the first fixation: on the camera
  EXPECT_EQ(g[0][1], 0.0);
  int saccades = 0;
  double fastest = 0, before = 0;
  for (size_t f = 1; f < g.size(); ++f) {
    const double v = std::hypot(g[f][0] - g[f - 1][0], g[f][1] - g[f - 1][1]) * kRate;  // deg/s
    EXPECT_EQ(g[f][0], g[f][2]);  // both eyes alike
    fastest = std::max(fastest, v);
    saccades += v > 30 && before <= 30;  // the first fast frame of a saccade
    before = v;
    EXPECT_LE(std::abs(g[f][0]), 12 + 1e-9);
    EXPECT_LE(std::abs(g[f][1]), 8 + 1e-9);
  }
  // 10 s of fixations of 0.25 to 0.8 s: some 12 to 40 saccades, none faster than the main
  // sequence allows for the largest jump (28.8 degrees: 1.875 * 28.8 / 0.103 = 524 deg/s).
  EXPECT_GE(saccades, 12);
  EXPECT_LE(saccades, 40);
  EXPECT_LT(fastest, 530);
  EXPECT_GT(fastest, 150);
}

TEST(GazeScript, TheEyesTurnBackWhileTheHeadTurns) {
  // The head turns 10 degrees toward +x over the take; the first fixation (on the camera)
  // is held, so the eyes turn -10 degrees in the head.
  std::vector<Eigen::Matrix3d> head;
  for (int f = 0; f < 24; ++f)
    head.push_back(
        Eigen::AngleAxisd(f / 23.0 * 10 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix());
  Random rng(3);
  const auto g = ScriptedGaze(head, kRate, rng);  // 0.2 s: within the first fixation
  EXPECT_NEAR(g.back()[0], -10, 1e-9);
  EXPECT_NEAR(g.back()[1], 0, 1e-9);
  EXPECT_NEAR(g.front()[0], 0, 1e-12);
}

}  // namespace
}  // namespace facestudy::actors
