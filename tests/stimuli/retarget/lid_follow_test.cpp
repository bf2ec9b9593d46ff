// Lids that follow the eyes: each look shape's weight by the sign and size of the gaze
// (left and right eyes mirrored), the blink letting the looks go, a rig without the
// eyeballs' vertices, and the look shapes of the built-in scan actor and of an OBJ folder.
#include "stimuli/retarget/lid_follow.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stimuli/actors/scan_actor.h"
#include "stimuli/model/obj.h"
#include "tests/temp_dir.h"

namespace facestudy::retarget {
namespace {

constexpr double kDeg = M_PI / 180;

TEST(LidFollow, EachLookWeighsItsShareOfTheFullLook) {
  // Left eye 15 degrees out (+x) and 6 down; right eye 15 degrees toward +x (in) and 9 up.
  const auto w = LookWeights(Eigen::Vector4d(15 * kDeg, -6 * kDeg, 15 * kDeg, 9 * kDeg),
                             Eigen::Vector2d::Zero());
  EXPECT_NEAR(w[0][kLookOut], 15 / kLookShapeDeg, 1e-6);
  EXPECT_EQ(w[0][kLookIn], 0);
  EXPECT_NEAR(w[0][kLookDown], 6 / kLookShapeDeg, 1e-6);
  EXPECT_EQ(w[0][kLookUp], 0);
  EXPECT_NEAR(w[1][kLookIn], 15 / kLookShapeDeg, 1e-6);
  EXPECT_EQ(w[1][kLookOut], 0);
  EXPECT_NEAR(w[1][kLookUp], 9 / kLookShapeDeg, 1e-6);
  EXPECT_EQ(w[1][kLookDown], 0);
  // Beyond the full look: 1. Straight ahead: nothing.
  const auto far = LookWeights(Eigen::Vector4d(-80 * kDeg, 0, 0, -80 * kDeg), {0, 0});
  EXPECT_EQ(far[0][kLookIn], 1);
  EXPECT_EQ(far[1][kLookDown], 1);
  for (const auto& eye : LookWeights(Eigen::Vector4d::Zero(), {0, 0}))
    for (float x : eye) EXPECT_EQ(x, 0);
}

TEST(LidFollow, ABlinkLetsTheLooksGo) {
  const Eigen::Vector4d down(0, -15 * kDeg, 0, -15 * kDeg);
  const auto half = LookWeights(down, {0.5, 1.0});
  EXPECT_NEAR(half[0][kLookDown], 0.5 * 15 / kLookShapeDeg, 1e-6);
  EXPECT_EQ(half[1][kLookDown], 0);
  const auto over = LookWeights(down, {-0.2, 1.3});  // weights out of 0..1 are clamped
  EXPECT_NEAR(over[0][kLookDown], 15 / kLookShapeDeg, 1e-6);
  EXPECT_EQ(over[1][kLookDown], 0);
}

// A model of 4 vertices: 0-1 an upper lid of the left eye, 2 its eyeball, 3 the right lid.
model::BlendshapeModel FourVertices() {
  model::BlendshapeModel m;
  m.neutral.vertices = Eigen::Matrix3Xd::Zero(3, 4);
  Eigen::Matrix3Xd down = Eigen::Matrix3Xd::Zero(3, 4);
  down.col(0) << 0, -6, 0;
  down.col(1) << 0, -3, 0;
  down.col(2) << 0, -1, 0;  // on the eyeball: left out, the eyeball turns rigidly
  Eigen::Matrix3Xd up_r = Eigen::Matrix3Xd::Zero(3, 4);
  up_r.col(3) << 0, 2, 0;
  m.look_labels = {"eyeLookDown_L", "eyeLookUp_R"};
  m.look_deltas = {down, up_r};
  return m;
}

TEST(LidFollow, TheRigMovesTheLidsAndNotTheEyeballs) {
  EyeRig eyes;
  eyes.vertices[0] = {2};
  const LidRig rig = LidRigOf(FourVertices(), eyes);
  ASSERT_TRUE(rig.valid());
  EXPECT_EQ(rig.vertices[0][kLookDown], (std::vector<int>{0, 1}));
  EXPECT_EQ(rig.vertices[1][kLookUp], (std::vector<int>{3}));
  EXPECT_TRUE(rig.vertices[0][kLookUp].empty());
  Eigen::Matrix3Xf mesh = Eigen::Matrix3Xf::Zero(3, 4);
  const double a = kLookShapeDeg / 2 * kDeg;  // half the full look: half the shape
  FollowLids(rig, Eigen::Vector4d(0, -a, 0, a), {0, 0}, mesh);
  EXPECT_NEAR(mesh(1, 0), -3, 1e-5);
  EXPECT_NEAR(mesh(1, 1), -1.5, 1e-5);
  EXPECT_EQ(mesh(1, 2), 0);
  EXPECT_NEAR(mesh(1, 3), 1, 1e-5);
  EXPECT_FALSE(LidRigOf(model::BlendshapeModel{}, eyes).valid());
}

class LidFollowFolder : public test::TempDir {};

TEST_F(LidFollowFolder, TheScanActorHasTheEightLookShapesAndAnObjFolderKeepsThem) {
  const actors::ScanActor scan = actors::MakeScanActor(1);
  const auto& m = scan.model;
  ASSERT_EQ(m.look_labels, (std::vector<std::string>{
                               "eyeLookDown_L", "eyeLookDown_R", "eyeLookIn_L", "eyeLookIn_R",
                               "eyeLookOut_L", "eyeLookOut_R", "eyeLookUp_L", "eyeLookUp_R"}));
  // eyeLookDown_L moves the actor's left upper lid (+x) down by millimetres.
  const Eigen::Matrix3Xd& down = m.look_deltas[0];
  Eigen::Index most = 0;
  down.colwise().norm().maxCoeff(&most);
  EXPECT_GT(m.neutral.vertices(0, most), 20);
  EXPECT_LT(down(1, most), -4);
  EXPECT_EQ(m.shape_count(), static_cast<int>(actors::ScanActorLabels().size()));
  const EyeRig eyes = EyeRigOf(m.neutral);
  const LidRig rig = LidRigOf(m, eyes);
  for (int s = 0; s < 2; ++s)
    for (int d = 0; d < 4; ++d) EXPECT_GT(rig.vertices[s][d].size(), 500u) << s << " " << d;
  // Written as an OBJ folder and read back: the same look shapes, to the file's 5 decimals.
  model::BlendshapeModel some = m;  // one AU shape is enough
  some.labels.resize(1), some.deltas.resize(1);
  model::WriteObjFolder(some, dir_);
  const model::BlendshapeModel back = model::ReadObjFolder(dir_);
  ASSERT_EQ(back.look_labels, m.look_labels);
  EXPECT_EQ(back.labels, some.labels);
  EXPECT_TRUE(back.warnings.empty());
  for (size_t i = 0; i < back.look_deltas.size(); ++i)
    EXPECT_LT((back.look_deltas[i] - m.look_deltas[i]).cwiseAbs().maxCoeff(), 2e-5);
}

TEST_F(LidFollowFolder, ALookShapeOfAnotherTopologyIsSkippedWithAWarning) {
  Write("neutral.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  Write("AU01.obj", "v 0 0 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  Write("eyeLookDown_L.obj", "v 0 -1 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  Write("eyeLookUp_L.obj", "v 0 0 0\nv 1 0 0\nf 1 2 2\n");  // 2 vertices
  const model::BlendshapeModel m = model::ReadObjFolder(dir_);
  EXPECT_EQ(m.labels, std::vector<std::string>{"AU01"});
  ASSERT_EQ(m.look_labels, std::vector<std::string>{"eyeLookDown_L"});
  EXPECT_NEAR(m.look_deltas[0](1, 0), -1, 1e-9);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("eyeLookUp_L.obj"), std::string::npos) << m.warnings[0];
  EXPECT_NE(m.warnings[0].find("skipped"), std::string::npos) << m.warnings[0];
}

TEST(LidFollow, EachEyesBlinkRowIsItsOwnOrTheBilateralOne) {
  EXPECT_EQ(BlinkRows({"AU01", "AU12", "AU45"}), (std::array<int, 2>{2, 2}));
  EXPECT_EQ(BlinkRows({"AU45", "AU45L", "AU45R"}), (std::array<int, 2>{1, 2}));
  EXPECT_EQ(BlinkRows({"AU01", "AU45R"}), (std::array<int, 2>{-1, 1}));
  EXPECT_EQ(BlinkRows({}), (std::array<int, 2>{-1, -1}));
}

TEST(LidFollow, LookNamesInEverySpelling) {
  EXPECT_EQ(model::CanonicalLookLabel("eyeLookDown_L"), "eyeLookDown_L");
  EXPECT_EQ(model::CanonicalLookLabel("eyelookup_r"), "eyeLookUp_R");
  EXPECT_EQ(model::CanonicalLookLabel("eyeLookOutLeft"), "eyeLookOut_L");
  EXPECT_EQ(model::CanonicalLookLabel("EYELOOKINRIGHT"), "eyeLookIn_R");
  for (const char* no : {"eyeLookDown", "eyeLookSide_L", "eyeBlink_L", "AU45", "eyeLookDown_LL"})
    EXPECT_EQ(model::CanonicalLookLabel(no), "") << no;
}

}  // namespace
}  // namespace facestudy::retarget
