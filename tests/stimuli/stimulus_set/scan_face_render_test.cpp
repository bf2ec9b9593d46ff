// The built-in scan actor's first frame as a stimulus set renders it (the framed camera,
// per-vertex lighting, no MSAA), checked by property: the ears are opaque skin (a pixel
// of theirs is the same over two backgrounds) while the neck still fades; and with
// --eyes static the eyes look like eyes (iris and pupil centred, sclera no brighter than
// the skin's highlights, no dark socket around the eyeball inside the lids).
// FACESTUDY_TEST_PICTURES=DIR writes the frames rendered (grey | green) there as PNGs.
#include <gtest/gtest.h>

#include "stimuli/retarget/eye_gaze.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "facestudy/common/input_error.h"
#include "stimuli/actors/ict_head.h"
#include "stimuli/actors/scan_actor.h"
#include "stimuli/render/camera_matrices.h"
#include "stimuli/stimulus_set/drawn_face.h"
#include "stimuli/stimulus_set/pictures.h"

namespace facestudy::stimulus_set {
namespace {

using Image = std::vector<uint8_t>;  // 480 x 640 x 3, rows top-down

constexpr int kW = 480, kH = 640;

const actors::ScanActor& Scan() {
  static const actors::ScanActor a = [] {
    actors::ScanActor s = actors::MakeScanActor(1);
    s.model.texture_png = s.texture_png;
    return s;
  }();
  return a;
}

// Frame 0 of a movie of the neutral face, as the stimulus set frames and lights it.
struct Frame {
  Image rgb, rgb_green;  // over the set's grey background, and over pure green
  render::Camera camera;
};

// Renders the neutral (or `positions`, 3 x V) with the faces `keep` (#F flags) drawn, framed as a
// stimulus set frames it or, if given, from `camera`; nullopt without an EGL display. Writes the
// two pictures to $FACESTUDY_TEST_PICTURES/<name>.png when that is set.
std::optional<Frame> RenderNeutral(const std::vector<bool>& keep, const std::string& name,
                                   const render::Camera* camera = nullptr,
                                   const Eigen::Matrix3Xd* positions = nullptr) {
  const model::BlendshapeModel& m = Scan().model;
  MovieScene scene;
  scene.texture = LoadTexture(m);
  const model::RenderTopology sub = model::SeamSplitTopology(m.neutral, keep);
  scene.sub = &sub;
  scene.uv = sub.uvs;
  scene.renderer.msaa_samples = 0;
  scene.renderer.per_vertex_lighting = true;
  scene.neutral = (positions ? *positions : m.neutral.vertices).cast<float>();
  Frame f;
  try {
    for (const bool green : {false, true}) {
      render::RendererOptions o = scene.renderer;
      if (green) o.background = Eigen::Vector3f(0, 1, 0);
      render::OffscreenRenderer r(o);
      if (!green) f.camera = camera ? *camera : FrameFace(scene, scene.neutral, kFaceCoverage, r);
      r.SetMesh(sub.faces, scene.uv, scene.texture.rgba, scene.texture.width, scene.texture.height);
      const Eigen::Matrix3Xf v = scene.neutral * sub.positions_t;
      r.Render(v, sub.Normals(scene.neutral, v), f.camera, green ? &f.rgb_green : &f.rgb);
    }
  } catch (const InputError&) {
    return std::nullopt;
  }
  if (const char* dump = std::getenv("FACESTUDY_TEST_PICTURES"))
    std::ofstream(std::string(dump) + "/" + name + ".png", std::ios::binary)
        << ImageGridPng({f.rgb, f.rgb_green}, {"grey", "green"}, kW, kH, 2, 1);
  return f;
}

std::optional<Frame> RenderNeutral(EyeGeometry eyes) {
  const model::BlendshapeModel& m = Scan().model;
  return RenderNeutral(DrawnFaces(m.neutral, eyes, LoadTexture(m)),
                       eyes == EyeGeometry::kNone ? "none" : "static");
}

// Pixel (column, row) of model-frame point p under `cam`, rows top-down.
Eigen::Vector2d Project(const render::Camera& cam, const Eigen::Vector3d& p) {
  const Eigen::Matrix4f vp = render::Perspective(cam.vertical_fov_deg, static_cast<float>(kW) / kH,
                                                 cam.near_mm, cam.far_mm) *
                             render::LookAt(cam.eye, cam.target, Eigen::Vector3f::UnitY());
  const Eigen::Vector4f c =
      vp * Eigen::Vector4f(p.cast<float>().x(), p.cast<float>().y(), p.cast<float>().z(), 1.0f);
  return {(c.x() / c.w() + 1) * 0.5 * kW, (1 - c.y() / c.w()) * 0.5 * kH};
}

const Frame* FrameOf(EyeGeometry eyes) {
  static const std::optional<Frame> none = RenderNeutral(EyeGeometry::kNone),
                                    eyeballs = RenderNeutral(EyeGeometry::kStatic);
  const auto& f = eyes == EyeGeometry::kNone ? none : eyeballs;
  return f ? &*f : nullptr;
}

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

double Luma(const Image& rgb, size_t i) {
  return 0.299 * rgb[i * 3] + 0.587 * rgb[i * 3 + 1] + 0.114 * rgb[i * 3 + 2];
}

// One eye as frame 0 shows it: the lid opening (pixels where one sees into the head when
// the eye sockets and eyeballs are left out but lids and lashes drawn: the green
// background shows there), the
// projected front pole of its eyeball (the cornea's apex, its frontmost vertex: the
// eye looks along +z, at the camera) and the iris radius in pixels.
struct EyeView {
  std::vector<size_t> opening;
  Eigen::Vector2d pole;
  double iris_px = 0;
};

std::array<EyeView, 2> EyeViews(const Frame& eyes) {
  const model::TriangleMesh& mesh = Scan().model.neutral;
  std::vector<bool> keep = DrawnFaces(mesh, EyeGeometry::kStatic, LoadTexture(Scan().model));
  for (int f = 0; f < mesh.face_count(); ++f) {
    const std::string& part =
        mesh.part_names[static_cast<size_t>(mesh.face_parts[static_cast<size_t>(f)])];
    if (part.rfind("eye_socket", 0) == 0 || part.rfind("eyeball", 0) == 0)
      keep[static_cast<size_t>(f)] = false;
  }
  const std::optional<Frame> lids = RenderNeutral(keep, "lids", &eyes.camera);
  std::array<EyeView, 2> out;
  const double mm_per_px = 2 * (eyes.camera.eye - eyes.camera.target).norm() *
                           std::tan(eyes.camera.vertical_fov_deg * M_PI / 360) / kH;
  for (int side = 0; side < 2; ++side) {
    const model::FacePart* part = nullptr;
    for (const auto& p : actors::BuiltinFaceAsset().parts)
      if (p.name == (side == 0 ? "eyeball_sclera_right" : "eyeball_sclera_left")) part = &p;
    EyeView& e = out[static_cast<size_t>(side)];
    Eigen::Vector3d front(0, 0, -1e9);
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (int f = part->first_face; f < part->first_face + part->face_count; ++f)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d p = mesh.vertices.col(mesh.faces(k, f));
        if (p.z() > front.z()) front = p;
        const Eigen::Vector2d q = Project(eyes.camera, p);
        lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
      }
    e.pole = Project(eyes.camera, front);
    e.iris_px = 6.0 / mm_per_px;
    for (int y = std::max(0, static_cast<int>(lo.y()));
         y <= std::min(kH - 1, static_cast<int>(hi.y())); ++y)
      for (int x = std::max(0, static_cast<int>(lo.x()));
           x <= std::min(kW - 1, static_cast<int>(hi.x())); ++x) {
        const size_t i = static_cast<size_t>(y) * kW + x;
        if (lids->rgb_green[i * 3] < 20 && lids->rgb_green[i * 3 + 1] > 235) e.opening.push_back(i);
      }
  }
  return out;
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

// The centroid (pixels) of the darkest twentieth of `idx` in `rgb`: the pupil.
Eigen::Vector2d PupilCentroid(const Image& rgb, const std::vector<size_t>& idx) {
  std::vector<std::pair<double, size_t>> by_luma;
  for (size_t i : idx) by_luma.push_back({Luma(rgb, i), i});
  std::sort(by_luma.begin(), by_luma.end());
  const size_t n = by_luma.size() / 20;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (size_t k = 0; k < n; ++k)
    c += Eigen::Vector2d(by_luma[k].second % kW + 0.5, by_luma[k].second / kW + 0.5) / n;
  return c;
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
