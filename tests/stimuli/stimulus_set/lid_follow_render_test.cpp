// The lids follow the eyes in the rendered frame: looking down, the upper lid rides down
// with the eye (retarget/lid_follow.h on the scan actor's look shapes), so that the lid's
// margin over the pupil keeps its height; without the look shapes the pupil sinks away
// from a lid that stays. Frames: scan_face_frames.h.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "stimuli/actors/ict_head.h"
#include "stimuli/retarget/eye_gaze.h"
#include "stimuli/retarget/lid_follow.h"
#include "stimuli/stimulus_set/drawn_face.h"
#include "tests/stimuli/stimulus_set/scan_face_frames.h"

namespace facestudy::stimulus_set {
namespace {

using namespace testing;

// Per eye: the pupil's row minus the row of the upper lid's margin above it (the top of
// the lid opening in the pupil's column), in pixels.
struct LidGap {
  std::array<double, 2> gap{0, 0};
  std::array<double, 2> pupil_row{0, 0};
};

LidGap GapsOf(const Frame& frame, const std::array<EyeView, 2>& views) {
  LidGap out;
  for (size_t s = 0; s < 2; ++s) {
    const Eigen::Vector2d pupil = PupilCentroid(frame.rgb, views[s].opening);
    const int column = static_cast<int>(pupil.x());
    int top = kH;
    for (size_t i : views[s].opening)
      if (static_cast<int>(i % kW) == column) top = std::min(top, static_cast<int>(i / kW));
    out.gap[s] = pupil.y() - (top + 0.5);
    out.pupil_row[s] = pupil.y();
  }
  return out;
}

// The scan actor's neutral with the eyes turned by `gaze` (degrees, both eyes) and, with
// `lids`, the lids following them (retarget::FollowLids, eyes open).
Eigen::Matrix3Xd Looking(const actors::Gaze& gaze, bool lids) {
  const model::BlendshapeModel& m = Scan().model;
  const retarget::EyeRig eyes = retarget::EyeRigOf(m.neutral);
  Eigen::Matrix3Xf v = m.neutral.vertices.cast<float>();
  const double y = gaze.yaw_deg * M_PI / 180, p = gaze.pitch_deg * M_PI / 180;
  if (lids)
    retarget::FollowLids(retarget::LidRigOf(m, eyes), Eigen::Vector4d(y, p, y, p),
                         Eigen::Vector2d::Zero(), v);
  retarget::RotateEyes(eyes, Eigen::Vector4d(y, p, y, p), v);
  return v.cast<double>();
}

// Looking 10 and 20 degrees down, the pupil sinks by 6 and 12 pixels; with the lids
// following, the gap between the pupil and the upper lid's margin stays within 2 pixels of
// its height at rest (about 8 px), and without them it grows by more than 4.
TEST(LidFollowRender, TheUpperLidRidesOnADownwardGaze) {
  const Frame* eyes = FrameOf(EyeGeometry::kStatic);
  if (!eyes) GTEST_SKIP() << "no EGL display on this machine";
  const std::vector<bool> keep =
      DrawnFaces(Scan().model.neutral, EyeGeometry::kStatic, LoadTexture(Scan().model));
  const LidGap rest = GapsOf(*eyes, EyeViews(*eyes));
  for (const double down : {10.0, 20.0}) {
    const actors::Gaze gaze{0, -down};
    const Eigen::Matrix3Xd with = Looking(gaze, true), without = Looking(gaze, false);
    const auto f_with = RenderNeutral(keep, "lids_follow", &eyes->camera, &with);
    const auto f_without = RenderNeutral(keep, "lids_still", &eyes->camera, &without);
    ASSERT_TRUE(f_with && f_without);
    const LidGap w = GapsOf(*f_with, EyeViews(*f_with, &with));
    const LidGap wo = GapsOf(*f_without, EyeViews(*f_without));
    for (size_t s = 0; s < 2; ++s) {
      EXPECT_GT(w.pupil_row[s] - rest.pupil_row[s], down / 2) << "eye " << s;
      EXPECT_LT(std::abs(w.gap[s] - rest.gap[s]), 2.0) << "eye " << s << ", " << down << " down";
      EXPECT_GT(wo.gap[s] - rest.gap[s], 4.0) << "eye " << s << ", " << down << " down";
      std::cout << down << " degrees down, eye " << s << ": pupil sank "
                << w.pupil_row[s] - rest.pupil_row[s] << " px; pupil to lid " << rest.gap[s]
                << " px at rest, " << w.gap[s] << " px with the lids following, " << wo.gap[s]
                << " px without\n";
    }
  }
}

}  // namespace
}  // namespace facestudy::stimulus_set
