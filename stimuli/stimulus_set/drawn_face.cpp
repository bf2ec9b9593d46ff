#include "stimuli/stimulus_set/drawn_face.h"

#include <algorithm>
#include <cmath>

#include "stimuli/metrics/stimulus_metrics.h"

namespace facestudy::stimulus_set {

namespace {

// Texture alpha (0-255) at uv, nearest texel, v up.
int Alpha(const Texture& t, const Eigen::Vector2d& uv) {
  const int x = std::clamp(static_cast<int>(uv.x() * t.width), 0, t.width - 1);
  const int y = std::clamp(static_cast<int>((1.0 - uv.y()) * t.height), 0, t.height - 1);
  return t.rgba[(static_cast<size_t>(y) * t.width + x) * 4 + 3];
}

bool Transparent(const model::TriangleMesh& mesh, int f, const Texture& t) {
  if (mesh.uvs.cols() == 0 || mesh.face_uvs.cols() != mesh.faces.cols()) return false;
  const Eigen::Vector2d a = mesh.uvs.col(mesh.face_uvs(0, f)),
                        b = mesh.uvs.col(mesh.face_uvs(1, f)),
                        c = mesh.uvs.col(mesh.face_uvs(2, f));
  for (const Eigen::Vector2d& p :
       {a, b, c, Eigen::Vector2d((a + b) / 2), Eigen::Vector2d((b + c) / 2),
        Eigen::Vector2d((a + c) / 2), Eigen::Vector2d((a + b + c) / 3)})
    if (Alpha(t, p) >= 3) return false;
  return true;
}

bool IsEye(const std::string& part) {
  return part.rfind("eyeball", 0) == 0 || part.rfind("eyelashes", 0) == 0;
}

}  // namespace

std::vector<bool> DrawnFaces(const model::TriangleMesh& mesh, EyeGeometry eyes,
                             const Texture& texture) {
  std::vector<bool> keep(static_cast<size_t>(mesh.face_count()), true);
  const bool parts = mesh.face_parts.size() == keep.size();
  for (int f = 0; f < mesh.face_count(); ++f) {
    const size_t i = static_cast<size_t>(f);
    const std::string* part =
        parts ? &mesh.part_names[static_cast<size_t>(mesh.face_parts[i])] : nullptr;
    if (part && (eyes == EyeGeometry::kNone || eyes == EyeGeometry::kAuto) && IsEye(*part))
      keep[i] = false;
    else if (Transparent(mesh, f, texture))
      keep[i] = false;
  }
  return keep;
}

model::RenderTopology DrawnTopology(const model::TriangleMesh& mesh, EyeGeometry eyes,
                                    int subdivision, const Texture& texture) {
  const std::vector<bool> keep = DrawnFaces(mesh, eyes, texture);
  const bool subdivide =
      subdivision > 0 || (subdivision < 0 && mesh.vertex_count() < kSubdivideBelowVertices);
  return subdivide ? model::SubdividedTopology(mesh, keep) : model::SeamSplitTopology(mesh, keep);
}

render::Camera FrameFace(const MovieScene& scene, const Eigen::Matrix3Xf& neutral, double coverage,
                         render::OffscreenRenderer& renderer) {
  render::Camera cam = StimulusCamera();
  renderer.SetMesh(scene.sub->faces, scene.uv, scene.texture.rgba, scene.texture.width,
                   scene.texture.height);
  const Eigen::Matrix3Xf v = neutral * scene.sub->positions_t;
  const Eigen::Matrix3Xf n = scene.sub->Normals(neutral, v);
  const int w = renderer.width(), h = renderer.height();
  const Eigen::Vector3f bg = scene.renderer.background;
  std::vector<uint8_t> rgb;
  for (int round = 0; round < 3; ++round) {
    renderer.Render(v, n, cam, &rgb);
    const double c = metrics::FaceCoverage(rgb, bg);
    if (c <= 0) break;
    // The centroid of the face's pixels, in pixels from the image centre.
    double sx = 0, sy = 0, count = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const uint8_t* p = &rgb[(static_cast<size_t>(y) * w + x) * 3];
        const double d = std::abs(p[0] - bg.x() * 255) + std::abs(p[1] - bg.y() * 255) +
                         std::abs(p[2] - bg.z() * 255);
        if (d > 6) sx += x + 0.5 - w / 2.0, sy += y + 0.5 - h / 2.0, count += 1;
      }
    const float distance = (cam.eye - cam.target).norm();
    const float mm_per_px =
        2.0f * distance * std::tan(cam.vertical_fov_deg * static_cast<float>(M_PI) / 360.0f) / h;
    const Eigen::Vector3f shift(static_cast<float>(sx / count) * mm_per_px,
                                -static_cast<float>(sy / count) * mm_per_px, 0.0f);
    const Eigen::Vector3f axis = (cam.eye - cam.target).normalized();
    cam.target += shift;
    cam.eye = cam.target + axis * distance * static_cast<float>(std::sqrt(c / coverage));
  }
  return cam;
}

}  // namespace facestudy::stimulus_set
