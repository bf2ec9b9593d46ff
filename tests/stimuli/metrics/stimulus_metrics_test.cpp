// The paper's stimulus measures, against answers worked by hand.
#include <gtest/gtest.h>

#include "stimuli/metrics/stimulus_metrics.h"

namespace facestudy::metrics {
namespace {

TEST(StimulusMetrics, HeadSpeedOfAStraightLineIsItsLengthOverTheDuration) {
  // 120 frames at 120 Hz along x at 1 mm per frame: 119 mm in 1 s (n / rate).
  std::vector<Eigen::Isometry3d> m(120, Eigen::Isometry3d::Identity());
  for (int i = 0; i < 120; ++i) m[static_cast<size_t>(i)].translation().x() = i;
  EXPECT_NEAR(HeadSpeedMmPerS(m, 120.0, 0), 119.0, 1e-9);
  // Smoothing a straight line shortens it only at the ends.
  EXPECT_NEAR(HeadSpeedMmPerS(m, 120.0, 4), 119.0 - 4.0, 1e-9);
  // Alternating jitter of 0.1 mm adds length that smoothing takes out.
  for (int i = 0; i < 120; ++i)
    m[static_cast<size_t>(i)].translation() = Eigen::Vector3d(i % 2 * 0.1, 0, 0);
  EXPECT_NEAR(HeadSpeedMmPerS(m, 120.0, 0), 119 * 0.1, 1e-9);
  EXPECT_LT(HeadSpeedMmPerS(m, 120.0, 4), 0.2 * 11.9);
  EXPECT_EQ(HeadSpeedMmPerS({Eigen::Isometry3d::Identity()}, 120.0), 0.0);
}

TEST(StimulusMetrics, MeshDifferenceIsTheMeanVertexDistance) {
  MeshDifference d;
  Eigen::Matrix3Xf a = Eigen::Matrix3Xf::Zero(3, 2), b = a;
  b(0, 0) = 3, b(1, 0) = 4;  // one vertex 5 mm away, the other equal: mean 2.5
  d.Add(a, b);
  d.Add(a, a);
  EXPECT_NEAR(d.Mean(), 1.25, 1e-6);
}

TEST(StimulusMetrics, CoverageAndBorderOfAFrame) {
  const int w = 4, h = 4;
  const Eigen::Vector3f bg(0.5f, 0.5f, 0.5f);  // 128 per channel
  std::vector<uint8_t> rgb(w * h * 3, 128);
  EXPECT_EQ(FaceCoverage(rgb, bg), 0.0);
  EXPECT_FALSE(TouchesFrameBorder(rgb, w, h, bg));
  auto set = [&](int x, int y, uint8_t v) {
    for (int c = 0; c < 3; ++c) rgb[(static_cast<size_t>(y) * w + x) * 3 + c] = v;
  };
  set(1, 1, 200), set(2, 2, 200);  // the "face", inside
  set(2, 1, 130);                  // 6 in all: not face (the threshold is > 6)
  EXPECT_DOUBLE_EQ(FaceCoverage(rgb, bg), 2.0 / 16);
  EXPECT_FALSE(TouchesFrameBorder(rgb, w, h, bg));
  set(3, 2, 137);  // 27 > 24 on the right column
  EXPECT_TRUE(TouchesFrameBorder(rgb, w, h, bg));
}

}  // namespace
}  // namespace facestudy::metrics
