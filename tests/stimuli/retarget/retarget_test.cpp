// Retargeting: rigs by AU label, technique B's compound peak rig, head motion.
#include <gtest/gtest.h>

#include "facestudy/common/input_error.h"
#include "stimuli/render/motion_blur.h"
#include "stimuli/retarget/retarget.h"

namespace facestudy::retarget {
namespace {

model::BlendshapeModel TwoShapeModel() {
  model::BlendshapeModel m;
  m.neutral.vertices = Eigen::Matrix3Xd::Zero(3, 2);
  m.neutral.faces = Eigen::Matrix3Xi::Zero(3, 0);
  m.labels = {"AU12", "AU45"};
  m.deltas = {Eigen::Matrix3Xd::Constant(3, 2, 1.0), Eigen::Matrix3Xd::Constant(3, 2, -2.0)};
  return m;
}

TEST(Retarget, RigForAusFollowsTheLabelsAndNamesAMissingOne) {
  const model::BlendshapeModel m = TwoShapeModel();
  const Rig rig = RigForAus(m, {"AU45", "AU12"}, "scan");
  ASSERT_EQ(rig.deltas.size(), 2u);
  EXPECT_FLOAT_EQ(rig.deltas[0](0, 0), -2.0f);  // in the basis's order, not the model's
  EXPECT_FLOAT_EQ(rig.deltas[1](0, 0), 1.0f);
  try {
    RigForAus(m, {"AU12", "AU04"}, "scan");
    ADD_FAILURE() << "no error for an AU the model lacks";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("AU04"), std::string::npos) << e.what();
  }
}

TEST(Retarget, CompoundPeakRigIsTheWeightedSumAndTheBlink) {
  const Rig a = RigForAus(TwoShapeModel(), {"AU12", "AU45"}, "scan");
  const Eigen::Matrix3Xf blink = Eigen::Matrix3Xf::Constant(3, 2, 5.0f);
  const Rig b = CompoundPeakRig(a, Eigen::Vector2d(0.5, 0.25), &blink);
  ASSERT_EQ(b.deltas.size(), 2u);
  EXPECT_FLOAT_EQ(b.deltas[0](1, 1), 0.5f * 1 + 0.25f * -2);
  EXPECT_FLOAT_EQ(b.deltas[1](2, 0), 5.0f);
  // At peak weight 1 and blink 0, B's mesh is A's mesh at the peak weights.
  const Eigen::Matrix3Xf pb = Pose(b, Eigen::Vector2d(1, 0));
  const Eigen::Matrix3Xf pa = Pose(a, Eigen::Vector2d(0.5, 0.25));
  EXPECT_TRUE(pb.isApprox(pa));
  EXPECT_EQ(CompoundPeakRig(a, Eigen::Vector2d(1, 1), nullptr).deltas.size(), 1u);
}

TEST(Retarget, HeadMotionStartsAtIdentityAndMapsLabToModelAxes) {
  // The head moves 10 mm up (lab z) between frame 0 and 1: model y.
  std::vector<Eigen::Isometry3d> head(2, Eigen::Isometry3d::Identity());
  head[1].translation() = Eigen::Vector3d(0, 0, 10);
  const auto m = ModelHeadMotion(head, Eigen::Vector3d(0, 0, 0));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_TRUE(m[0].isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(m[1].translation().isApprox(Eigen::Vector3d(0, 10, 0)));
}

TEST(MotionBlur, AveragesEachGroupOfSubframesWithRounding) {
  render::MotionBlur blur(2, 4);
  const std::vector<std::vector<uint8_t>> sub{{0, 255}, {1, 255}, {1, 0}, {1, 0}};
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(blur.Add(sub[static_cast<size_t>(i)]));
  ASSERT_TRUE(blur.Add(sub[3]));
  EXPECT_EQ(blur.frame()[0], 1);                                 // (3 + 2) / 4
  EXPECT_EQ(blur.frame()[1], 128);                               // (510 + 2) / 4
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(blur.Add({10, 10}));  // the sums start again
  ASSERT_TRUE(blur.Add({10, 10}));
  EXPECT_EQ(blur.frame()[0], 10);
}

TEST(MotionBlur, EverySumOfThreeRoundsToNearest) {
  // Every byte value added three times, and the extremes: the table of means holds
  // (s + 1) / 3 up to 765.
  for (int v = 0; v < 256; ++v) {
    render::MotionBlur blur(2, 3);
    const uint8_t b = static_cast<uint8_t>(v), hi = static_cast<uint8_t>(255 - v);
    EXPECT_FALSE(blur.Add({b, 255}));
    EXPECT_FALSE(blur.Add({b, 255}));
    ASSERT_TRUE(blur.Add({hi, 255}));
    EXPECT_EQ(blur.frame()[0], (2 * v + 255 - v + 1) / 3) << v;
    EXPECT_EQ(blur.frame()[1], 255);
  }
}

}  // namespace
}  // namespace facestudy::retarget
