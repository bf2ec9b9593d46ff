// A closed blink is closed (retarget/lid_seal.h): at the blink shape's full weight, with
// the lids sealed, no dark pixel lies where the open eye's lid opening was, with every
// eye geometry; without the seal the eye socket (none) or the lashes the shape swings
// down (static, tracked) show there as a dark band, which is what the test would catch.
// Frames: scan_face_frames.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "stimuli/retarget/eye_gaze.h"
#include "stimuli/retarget/lid_seal.h"
#include "stimuli/stimulus_set/drawn_face.h"
#include "tests/stimuli/stimulus_set/scan_face_frames.h"

namespace facestudy::stimulus_set {
namespace {

using namespace testing;

// Luma below this, of 255, is dark: the skin about the eyes is 110 to 190, the socket and
// the lashes under 40.
constexpr double kDark = 70;

// The scan actor blinking at weight `w` (AU45), sealed or not, the eyes turned by `gaze`
// (radians, retarget/eye_gaze.h) when tracked.
Eigen::Matrix3Xd Blinking(double w, bool sealed, const Eigen::Vector4d& gaze) {
  const model::BlendshapeModel& m = Scan().model;
  Eigen::Matrix3Xf v =
      (m.neutral.vertices + w * m.deltas[static_cast<size_t>(m.Find("AU45"))]).cast<float>();
  if (sealed) retarget::SealLids(retarget::LidSealOf(m), Eigen::Vector2d(w, w), v);
  if (!gaze.isZero()) retarget::RotateEyes(retarget::EyeRigOf(m.neutral), gaze, v);
  return v.cast<double>();
}

// The dark pixels of `frame` among `region`.
int DarkPixels(const Frame& frame, const std::vector<size_t>& region) {
  return static_cast<int>(std::count_if(region.begin(), region.end(),
                                        [&](size_t i) { return Luma(frame.rgb, i) < kDark; }));
}

TEST(BlinkRender, AtAFullBlinkNoDarkPixelLiesBetweenTheLidsWithAnyEyes) {
  const Frame* open = FrameOf(EyeGeometry::kStatic);
  if (!open) GTEST_SKIP() << "no EGL display on this machine";
  std::vector<size_t> region;  // the open eyes' lid openings
  for (const EyeView& e : EyeViews(*open))
    region.insert(region.end(), e.opening.begin(), e.opening.end());
  ASSERT_GT(region.size(), 1000u);
  const struct {
    EyeGeometry eyes;
    Eigen::Vector4d gaze;
    const char* name;
  } modes[] = {{EyeGeometry::kNone, Eigen::Vector4d::Zero(), "none"},
               {EyeGeometry::kStatic, Eigen::Vector4d::Zero(), "static"},
               {EyeGeometry::kTracked, Eigen::Vector4d(0.15, -0.1, 0.15, -0.1), "tracked"}};
  for (const auto& mode : modes) {
    const EyeGeometry drawn = mode.eyes == EyeGeometry::kNone ? mode.eyes : EyeGeometry::kStatic;
    const std::vector<bool> keep =
        DrawnFaces(Scan().model.neutral, drawn, LoadTexture(Scan().model));
    int dark[2] = {0, 0};
    for (int sealed = 0; sealed < 2; ++sealed) {
      const Eigen::Matrix3Xd p = Blinking(1.0, sealed == 1, mode.gaze);
      const std::optional<Frame> f =
          RenderNeutral(keep, std::string("blink_") + mode.name, &open->camera, &p);
      ASSERT_TRUE(f);
      dark[sealed] = DarkPixels(*f, region);
    }
    std::cout << "eyes " << mode.name << ": " << dark[1] << " dark pixels between the closed lids ("
              << dark[0] << " unsealed) of " << region.size() << "\n";
    EXPECT_EQ(dark[1], 0) << mode.name;
    EXPECT_GT(dark[0], 20) << mode.name << ": the test would not see the band";
  }
}

// Half shut, the seal changes nothing but the lashes' fold: the lid is where the blink
// shape puts it, so the eye still shows between the lids.
TEST(BlinkRender, BelowTheSealsRampTheLidIsTheBlinkShapes) {
  const model::BlendshapeModel& m = Scan().model;
  const retarget::LidSeal seal = retarget::LidSealOf(m);
  ASSERT_TRUE(seal.valid());
  EXPECT_GT(seal.lash[0].size(), 100u);
  const Eigen::Matrix3Xd a = Blinking(retarget::kSealFrom, false, Eigen::Vector4d::Zero());
  const Eigen::Matrix3Xd b = Blinking(retarget::kSealFrom, true, Eigen::Vector4d::Zero());
  double lid_moved = 0;
  for (int s = 0; s < 2; ++s)
    for (int v : seal.lid[static_cast<size_t>(s)])
      lid_moved = std::max(lid_moved, (a.col(v) - b.col(v)).norm());
  EXPECT_EQ(lid_moved, 0.0);
  EXPECT_DOUBLE_EQ(retarget::SealRamp(1.0), 1.0);
  EXPECT_DOUBLE_EQ(retarget::SealRamp(retarget::kSealFrom), 0.0);
}

}  // namespace
}  // namespace facestudy::stimulus_set
