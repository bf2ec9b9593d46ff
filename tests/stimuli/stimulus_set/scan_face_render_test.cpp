// The built-in scan actor's first frame as a stimulus set renders it, checked by
// property: the ears are opaque skin (a pixel of theirs is the same over two backgrounds)
// while the neck still fades; and with --eyes static the eyes look like eyes (iris and
// pupil centred, sclera no brighter than the skin's highlights, no dark socket around the
// eyeball inside the lids). Frames: scan_face_frames.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>

#include "stimuli/actors/ict_head.h"
#include "stimuli/retarget/eye_gaze.h"
#include "stimuli/stimulus_set/drawn_face.h"
#include "tests/stimuli/stimulus_set/scan_face_frames.h"

namespace facestudy::stimulus_set {
namespace {

using namespace testing;

// Pixels (row-major indices) whose centres lie inside a projected triangle of `faces`
// (3 x F vertex indices of the scan mesh), at least 0.3 px inside its edges.
std::vector<size_t> CoveredPixels(const render::Camera& cam,
                                  const std::vector<Eigen::Vector3i>& faces) {
  const Eigen::Matrix3Xd& v = Scan().model.neutral.vertices;
  std::vector<uint8_t> hit(static_cast<size_t>(kW) * kH, 0);
  for (const Eigen::Vector3i& f : faces) {
    const std::array<Eigen::Vector2d, 3> t = {Project(cam, v.col(f[0])), Project(cam, v.col(f[1])),
                                              Project(cam, v.col(f[2]))};
    const Eigen::Vector2d lo = t[0].cwiseMin(t[1]).cwiseMin(t[2]),
                          hi = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
    for (int y = std::max(0, static_cast<int>(lo.y()));
         y <= std::min(kH - 1, static_cast<int>(hi.y())); ++y)
      for (int x = std::max(0, static_cast<int>(lo.x()));
           x <= std::min(kW - 1, static_cast<int>(hi.x())); ++x) {
        const Eigen::Vector2d c(x + 0.5, y + 0.5);
        bool inside = true, pos = true, neg = true;
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector2d a = t[static_cast<size_t>(k)],
                                b = t[static_cast<size_t>((k + 1) % 3)];
          const double len = (b - a).norm();
          if (len < 1e-9) inside = false;
          const double d =
              len < 1e-9 ? 0 : ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x()) / len;
          pos = pos && d > 0.3, neg = neg && d < -0.3;
        }
        if (inside && (pos || neg)) hit[static_cast<size_t>(y) * kW + x] = 1;
      }
  }
  std::vector<size_t> out;
  for (size_t i = 0; i < hit.size(); ++i)
    if (hit[i]) out.push_back(i);
  return out;
}

// Triangles of the "face" part all of whose vertices satisfy `in`.
template <typename Pred>
std::vector<Eigen::Vector3i> FaceTriangles(Pred in) {
  const model::TriangleMesh& mesh = Scan().model.neutral;
  std::vector<Eigen::Vector3i> out;
  for (int f = 0; f < mesh.face_count(); ++f) {
    if (mesh.part_names[static_cast<size_t>(mesh.face_parts[static_cast<size_t>(f)])] != "face")
      continue;
    const Eigen::Vector3i t = mesh.faces.col(f);
    if (in(mesh.vertices.col(t[0])) && in(mesh.vertices.col(t[1])) && in(mesh.vertices.col(t[2])))
      out.push_back(t);
  }
  return out;
}

// Pixels of `idx` that differ between the grey and the green background (any channel by
// more than 2 levels): not opaque.
int SeeThrough(const Frame& f, const std::vector<size_t>& idx) {
  int n = 0;
  for (size_t i : idx) {
    bool differs = false;
    for (size_t k = 0; k < 3; ++k)
      differs = differs || std::abs(f.rgb[i * 3 + k] - f.rgb_green[i * 3 + k]) > 2;
    n += differs;
  }
  return n;
}

// The ear: vertices of the face part more than 6 mm outside the jaw's top landmarks
// (0 and 16) and within 50 mm of them in height, the pinna as ICT models it.
TEST(ScanFaceRender, EarsAreOpaqueSkinAndTheNeckStillFades) {
  const Frame* f = FrameOf(EyeGeometry::kNone);
  if (!f) GTEST_SKIP() << "no EGL display on this machine";
  const Eigen::Vector3d jaw =
      Scan().model.neutral.vertices.col(actors::Landmark(actors::BuiltinFaceAsset(), 16));
  const auto ear =
      CoveredPixels(f->camera, FaceTriangles([&](const Eigen::Vector3d& p) {
                      return std::abs(p.x()) > jaw.x() + 6 && std::abs(p.y() - jaw.y()) < 50;
                    }));
  ASSERT_GT(ear.size(), 1500u);  // both ears, about 1,000 px each at 480 x 640
  EXPECT_EQ(SeeThrough(*f, ear), 0) << "of " << ear.size() << " ear pixels";
  const Eigen::Vector3d chin =
      Scan().model.neutral.vertices.col(actors::Landmark(actors::BuiltinFaceAsset(), 8));
  const auto neck = CoveredPixels(
      f->camera, FaceTriangles([&](const Eigen::Vector3d& p) { return p.y() < chin.y() - 60; }));
  ASSERT_GT(neck.size(), 1000u);
  EXPECT_GT(SeeThrough(*f, neck), static_cast<int>(neck.size() / 2));
}
// --eyes static: in each lid opening the darkest twentieth of the pixels (the pupil) has
// its centroid within a third of the iris radius of the eyeball's front pole, the sclera
// (the opening beyond 1.15 iris radii and a pixel from the pole: the iris's
// blurred rim and the cornea's bulge stay out) is on average no brighter than the skin's highlights
// (the 95th percentile of the face's brightness with --eyes none) and none of it is near black.
TEST(ScanFaceRender, StaticEyesHaveACentredIrisAPlainScleraAndNoSocketShowing) {
  const Frame* none = FrameOf(EyeGeometry::kNone);
  const Frame* eyes = FrameOf(EyeGeometry::kStatic);
  if (!none || !eyes) GTEST_SKIP() << "no EGL display on this machine";
  std::vector<double> skin;
  for (size_t i = 0; i < static_cast<size_t>(kW) * kH; ++i)
    if (none->rgb[i * 3 + 1] == none->rgb_green[i * 3 + 1]) skin.push_back(Luma(none->rgb, i));
  std::sort(skin.begin(), skin.end());
  const double highlight = skin[skin.size() * 95 / 100];
  for (const EyeView& e : EyeViews(*eyes)) {
    ASSERT_GT(e.opening.size(), 300u);
    std::vector<std::pair<double, size_t>> by_luma;
    for (size_t i : e.opening) by_luma.push_back({Luma(eyes->rgb, i), i});
    std::sort(by_luma.begin(), by_luma.end());
    Eigen::Vector2d dark = Eigen::Vector2d::Zero();
    const size_t n_dark = by_luma.size() / 20;
    for (size_t k = 0; k < n_dark; ++k)
      dark += Eigen::Vector2d(by_luma[k].second % kW + 0.5, by_luma[k].second / kW + 0.5) / n_dark;
    EXPECT_LT((dark - e.pole).norm(), e.iris_px / 3)
        << dark.transpose() << " vs " << e.pole.transpose();
    double sclera = 0;
    int n_sclera = 0, near_black = 0;
    for (size_t i : e.opening) {
      const Eigen::Vector2d q(i % kW + 0.5, i / kW + 0.5);
      if ((q - e.pole).norm() < 1.15 * e.iris_px + 1) continue;
      sclera += Luma(eyes->rgb, i), n_sclera += 1;
      near_black += Luma(eyes->rgb, i) < 40;
    }
    ASSERT_GT(n_sclera, 100);
    EXPECT_LE(sclera / n_sclera, highlight) << "sclera mean of " << n_sclera << " px";
    EXPECT_EQ(near_black, 0) << "of " << n_sclera << " sclera pixels";
    std::cout << "opening " << e.opening.size() << " px, dark centroid " << (dark - e.pole).norm()
              << " px from the pole (iris " << e.iris_px << " px), sclera mean "
              << sclera / n_sclera << " <= skin highlight " << highlight << ", near black "
              << near_black << "\n";
  }
}

// A gaze step of 12 degrees to the viewer's right, or 6 degrees down (looking
// up, the upper lid soon covers the pupil's top), moves each pupil's
// centroid in the frame by the projected motion of its cornea apex rotated about the
// eyeball's fitted centre, within a pixel; the lids do not move.
TEST(ScanFaceRender, AGazeStepMovesTheIrisByTheExpectedPixels) {
  const Frame* eyes = FrameOf(EyeGeometry::kStatic);
  if (!eyes) GTEST_SKIP() << "no EGL display on this machine";
  const model::FaceAsset& asset = actors::BuiltinFaceAsset();
  const Eigen::Matrix3Xd& neutral = Scan().model.neutral.vertices;
  const std::array<EyeView, 2> views = EyeViews(*eyes);
  const std::vector<bool> keep =
      DrawnFaces(Scan().model.neutral, EyeGeometry::kStatic, LoadTexture(Scan().model));
  for (const actors::Gaze gaze : {actors::Gaze{12, 0}, actors::Gaze{0, -6}}) {
    const Eigen::Matrix3Xd moved = actors::GazeRotated(asset, neutral, gaze);
    const std::optional<Frame> f = RenderNeutral(keep, "gaze", &eyes->camera, &moved);
    ASSERT_TRUE(f);
    for (int side = 0; side < 2; ++side) {
      const std::string sclera = side == 0 ? "eyeball_sclera_right" : "eyeball_sclera_left";
      int apex = -1;
      for (int f2 = 0; f2 < Scan().model.neutral.face_count(); ++f2)
        for (int k = 0; k < 3; ++k) {
          const int v = Scan().model.neutral.faces(k, f2);
          const auto& part = Scan().model.neutral.part_names[static_cast<size_t>(
              Scan().model.neutral.face_parts[static_cast<size_t>(f2)])];
          if (part == sclera && (apex < 0 || neutral(2, v) > neutral(2, apex))) apex = v;
        }
      const Eigen::Vector2d expected =
          Project(eyes->camera, moved.col(apex)) - Project(eyes->camera, neutral.col(apex));
      const auto& opening = views[static_cast<size_t>(side)].opening;
      const Eigen::Vector2d step =
          PupilCentroid(f->rgb, opening) - PupilCentroid(eyes->rgb, opening);
      EXPECT_LT((step - expected).norm(), 1.0)
          << "yaw " << gaze.yaw_deg << " pitch " << gaze.pitch_deg << ": moved " << step.transpose()
          << " px, expected " << expected.transpose();
      std::cout << "gaze (" << gaze.yaw_deg << ", " << gaze.pitch_deg << "): pupil moved "
                << step.transpose() << " px, apex " << expected.transpose() << " px\n";
    }
  }
}

// The pipeline's tracked eyes (retarget/eye_gaze.h on the scan model's named parts) turn
// the eyeballs as actors::GazeRotated does, so the pixel test above holds for the movies.
TEST(ScanFaceRender, TheTrackedEyesRigRotatesAsGazeRotated) {
  const model::FaceAsset& asset = actors::BuiltinFaceAsset();
  const Eigen::Matrix3Xd& neutral = Scan().model.neutral.vertices;
  const retarget::EyeRig rig = retarget::EyeRigOf(Scan().model.neutral);
  ASSERT_TRUE(rig.valid());
  for (const actors::Gaze gaze : {actors::Gaze{12, 0}, actors::Gaze{0, -6}, actors::Gaze{-8, 5}}) {
    const Eigen::Matrix3Xd expected = actors::GazeRotated(asset, neutral, gaze);
    Eigen::Matrix3Xf moved = neutral.cast<float>();
    const double y = gaze.yaw_deg * M_PI / 180, p = gaze.pitch_deg * M_PI / 180;
    retarget::RotateEyes(rig, Eigen::Vector4d(y, p, y, p), moved);
    EXPECT_LT((moved.cast<double>() - expected).cwiseAbs().maxCoeff(), 1e-3)
        << gaze.yaw_deg << ", " << gaze.pitch_deg;
  }
}

}  // namespace
}  // namespace facestudy::stimulus_set
