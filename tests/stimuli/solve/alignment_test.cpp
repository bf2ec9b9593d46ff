#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "facestudy/common/random.h"
#include "stimuli/mocap/gap_fill.h"
#include "stimuli/mocap/rigid_align.h"

namespace facestudy::mocap {
namespace {

TEST(ArunAlign, RecoversAKnownRotationAndTranslation) {
  Random rng(5);
  Eigen::Matrix3Xd from(3, 6);
  for (int i = 0; i < 6; ++i)
    from.col(i) =
        Eigen::Vector3d(rng.Uniform(-100, 100), rng.Uniform(-100, 100), rng.Uniform(-100, 100));
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  truth.translation() = Eigen::Vector3d(10, -20, 300);
  const Eigen::Matrix3Xd to = truth * from;
  const Eigen::Isometry3d t = ArunAlign(from, to);
  EXPECT_LT((t.linear() - truth.linear()).norm(), 1e-12);
  EXPECT_LT((t.translation() - truth.translation()).norm(), 1e-9);
}

TEST(ArunAlign, RejectsReflections) {
  // A mirrored copy: the best proper rotation, never a reflection.
  Eigen::Matrix3Xd from(3, 4);
  from << 0, 100, 0, 0, 0, 0, 100, 0, 0, 0, 0, 100;
  Eigen::Matrix3Xd to = from;
  to.row(0) *= -1;
  const Eigen::Isometry3d t = ArunAlign(from, to);
  EXPECT_NEAR(t.linear().determinant(), 1.0, 1e-12);
}

TEST(ArunAlign, CollinearSetsAreDetected) {
  Eigen::Matrix3Xd line(3, 3);
  line << 0, 1, 2, 0, 2, 4, 0, 3, 6;
  EXPECT_TRUE(IsCollinear(line));
  Eigen::Matrix3Xd tri(3, 3);
  tri << 0, 100, 0, 0, 0, 100, 0, 0, 0;
  EXPECT_FALSE(IsCollinear(tri));
}

MarkerSequence Cubic(int frames) {
  MarkerSequence s;
  s.rate_hz = 100;
  s.labels = {"A"};
  s.Resize(frames);
  for (int f = 0; f < frames; ++f) s.at(f, 0) = Eigen::Vector3d(0.001 * f * f, 2.0 * f, 5.0);
  return s;
}

TEST(GapFill, FillsInsideGapsByCubicSpline) {
  MarkerSequence s = Cubic(100);
  const MarkerSequence truth = s;
  for (int f = 40; f < 50; ++f) s.at(f, 0).setConstant(std::nan(""));
  const GapFillReport r = FillGaps(s);
  ASSERT_EQ(r.filled.size(), 1u);
  EXPECT_EQ(r.filled[0].gap.length, 10);
  for (int f = 40; f < 50; ++f) EXPECT_LT((s.at(f, 0) - truth.at(f, 0)).norm(), 0.02) << f;
}

TEST(GapFill, LeavesLongAndBoundaryGapsMissing) {
  MarkerSequence s = Cubic(200);
  for (int f = 0; f < 5; ++f) s.at(f, 0).setConstant(std::nan(""));
  for (int f = 50; f < 120; ++f) s.at(f, 0).setConstant(std::nan(""));  // 0.7 s > 0.5 s
  for (int f = 195; f < 200; ++f) s.at(f, 0).setConstant(std::nan(""));
  const GapFillReport r = FillGaps(s);
  EXPECT_TRUE(r.filled.empty());
  ASSERT_EQ(r.left.size(), 3u);
  EXPECT_EQ(r.left[0].reason, "at the start of the take");
  EXPECT_NE(r.left[1].reason.find("longer than"), std::string::npos);
  EXPECT_EQ(r.left[2].reason, "at the end of the take");
  EXPECT_EQ(CountMissing(s), 80);
}

// A gap limit that is no duration (-1 s, infinite, 1e10 s, which overflowed to a negative
// frame count and filled nothing): refused by the field's name, and FillGaps never
// runs with it.
TEST(GapFill, ALimitThatIsNoDurationIsRefusedByItsField) {
  for (const double bad : {-1.0, std::numeric_limits<double>::infinity(), 1e10, std::nan("")}) {
    GapFillOptions o;
    o.max_gap_s = bad;
    std::string error;
    EXPECT_FALSE(o.IsValid(&error)) << bad;
    EXPECT_NE(error.find("max_gap_s must be 0 to 3600 seconds"), std::string::npos) << error;
    MarkerSequence s = Cubic(100);
    EXPECT_THROW(FillGaps(s, o), std::invalid_argument) << bad;
  }
  GapFillOptions hour;
  hour.max_gap_s = 3600;
  std::string error;
  EXPECT_TRUE(hour.IsValid(&error));
  MarkerSequence s = Cubic(100);
  for (int f = 10; f < 90; ++f) s.at(f, 0).setConstant(std::nan(""));
  EXPECT_EQ(FillGaps(s, hour).filled.size(), 1u);  // no overflow: the long gap is filled
}

}  // namespace
}  // namespace facestudy::mocap
