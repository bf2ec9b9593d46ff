#include "tests/stimuli/stimulus_set/scan_face_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "facestudy/common/input_error.h"
#include "stimuli/actors/ict_head.h"
#include "stimuli/render/camera_matrices.h"
#include "stimuli/stimulus_set/drawn_face.h"
#include "stimuli/stimulus_set/pictures.h"

namespace facestudy::stimulus_set::testing {

const actors::ScanActor& Scan() {
  static const actors::ScanActor a = [] {
    actors::ScanActor s = actors::MakeScanActor(1);
    s.model.texture_png = s.texture_png;
    return s;
  }();
  return a;
}

std::optional<Frame> RenderNeutral(const std::vector<bool>& keep, const std::string& name,
                                   const render::Camera* camera,
                                   const Eigen::Matrix3Xd* positions) {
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

double Luma(const Image& rgb, size_t i) {
  return 0.299 * rgb[i * 3] + 0.587 * rgb[i * 3 + 1] + 0.114 * rgb[i * 3 + 2];
}

std::array<EyeView, 2> EyeViews(const Frame& eyes, const Eigen::Matrix3Xd* positions) {
  const model::TriangleMesh& mesh = Scan().model.neutral;
  std::vector<bool> keep = DrawnFaces(mesh, EyeGeometry::kStatic, LoadTexture(Scan().model));
  for (int f = 0; f < mesh.face_count(); ++f) {
    const std::string& part =
        mesh.part_names[static_cast<size_t>(mesh.face_parts[static_cast<size_t>(f)])];
    if (part.rfind("eye_socket", 0) == 0 || part.rfind("eyeball", 0) == 0)
      keep[static_cast<size_t>(f)] = false;
  }
  const std::optional<Frame> lids = RenderNeutral(keep, "lids", &eyes.camera, positions);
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

}  // namespace facestudy::stimulus_set::testing
