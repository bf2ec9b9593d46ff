#include "stimuli/stimulus_set/mesh_movie.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/stopwatch.h"
#include "media/background_encoder.h"
#include "stimuli/metrics/stimulus_metrics.h"
#include "stimuli/render/camera_matrices.h"
#include "stimuli/render/motion_blur.h"
#include "stimuli/stimulus_set/pictures.h"

namespace facestudy::stimulus_set {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int DrawsPerFrame(double motion_px, int sub_per_frame, bool every) {
  if (every || sub_per_frame < 2) return std::max(1, sub_per_frame);
  if (motion_px <= kStillPx) return 1;
  const int apart = static_cast<int>(std::ceil(motion_px / kSpacingPx));
  return std::clamp(apart, 2, sub_per_frame);
}

double ScreenMotionPx(const Eigen::Matrix3Xf& a, const Eigen::Matrix3Xf& b,
                      const render::Camera& camera, int w, int h) {
  const Eigen::Matrix4f m = render::Perspective(camera.vertical_fov_deg, static_cast<float>(w) / h,
                                                camera.near_mm, camera.far_mm) *
                            render::LookAt(camera.eye, camera.target, Eigen::Vector3f::UnitY());
  auto pixels = [&](const Eigen::Matrix3Xf& v) {
    const Eigen::Matrix4Xf clip = m * v.colwise().homogeneous();
    Eigen::Matrix2Xf px(2, v.cols());
    px.row(0) = (clip.row(0).array() / clip.row(3).array()) * (w / 2.0f);
    px.row(1) = (clip.row(1).array() / clip.row(3).array()) * (h / 2.0f);
    return px;
  };
  return a.cols() == 0 ? 0.0
                       : static_cast<double>((pixels(a) - pixels(b)).colwise().norm().maxCoeff());
}

namespace {

// The vertices of the model (V) that the drawn mesh uses: the rows of positions_t that
// hold an entry (a subdivision's or a seam split's), in order.
std::vector<int> DrawnVertices(const model::RenderTopology& sub) {
  std::vector<char> used(static_cast<size_t>(sub.positions_t.rows()), 0);
  for (int k = 0; k < sub.positions_t.outerSize(); ++k)
    for (Eigen::SparseMatrix<float>::InnerIterator it(sub.positions_t, k); it; ++it)
      if (it.value() != 0) used[static_cast<size_t>(it.row())] = 1;
  std::vector<int> out;
  for (size_t v = 0; v < used.size(); ++v)
    if (used[v]) out.push_back(static_cast<int>(v));
  return out;
}

// The pictures to draw of frame n: the means of its sub-frames' meshes in DrawsPerFrame
// groups.
std::vector<Eigen::Matrix3Xf> FramePictures(const MovieScene& scene, int n, int sub_per_frame,
                                            const std::function<Eigen::Matrix3Xf(int)>& mesh_at,
                                            bool every, const std::vector<int>& drawn) {
  std::vector<Eigen::Matrix3Xf> subs;
  for (int k = 0; k < sub_per_frame; ++k) subs.push_back(mesh_at(n * sub_per_frame + k));
  const double motion =
      sub_per_frame < 2 || every
          ? 0.0
          : ScreenMotionPx(subs.front()(Eigen::all, drawn), subs.back()(Eigen::all, drawn),
                           scene.camera, scene.video.width, scene.video.height);
  const int draws = DrawsPerFrame(motion, sub_per_frame, every);
  if (draws == sub_per_frame) return subs;
  // Picture j covers sub-frames j S / N to (j + 1) S / N: each sub-frame weighted by the
  // share of it inside.
  std::vector<Eigen::Matrix3Xf> out;
  const double span = static_cast<double>(sub_per_frame) / draws;
  for (int j = 0; j < draws; ++j) {
    Eigen::Matrix3Xf mean = Eigen::Matrix3Xf::Zero(3, subs.front().cols());
    for (int k = 0; k < sub_per_frame; ++k) {
      const double inside = std::min(k + 1.0, (j + 1) * span) - std::max<double>(k, j * span);
      if (inside > 0) mean += static_cast<float>(inside / span) * subs[static_cast<size_t>(k)];
    }
    out.push_back(std::move(mean));
  }
  return out;
}

}  // namespace

MovieResult RenderMeshMovie(const MovieScene& scene, render::OffscreenRenderer& renderer,
                            int frames, int sub_per_frame,
                            const std::function<Eigen::Matrix3Xf(int)>& mesh_at,
                            std::shared_ptr<const audio::Audio> sound, const fs::path& mp4,
                            const fs::path& filmstrip) {
  const bool every = scene.every_subframe;
  const std::vector<int> drawn = DrawnVertices(*scene.sub);
  const int w = scene.video.width, h = scene.video.height;
  const size_t bytes = static_cast<size_t>(w) * h * 3;
  MovieResult out;
  video::H264Options encoding = scene.video;
  encoding.audio = std::move(sound);
  video::BackgroundEncoder writer(mp4, encoding);
  std::map<int, render::MotionBlur> blur;  // by pictures per frame
  std::vector<uint8_t> rgb;
  std::vector<std::vector<uint8_t>> strip;
  std::vector<std::string> strip_captions;
  // The pictures of the frame being submitted, and what is in flight: (pictures of its
  // frame), oldest first.
  std::vector<Eigen::Matrix3Xf> pending;
  size_t next_picture = 0;
  int next_frame = 0;
  std::deque<int> in_flight;
  auto submit_next = [&] {
    auto tm = Clock::now();
    if (next_picture == pending.size()) {
      if (next_frame == frames) return;
      pending = FramePictures(scene, next_frame++, sub_per_frame, mesh_at, every, drawn);
      next_picture = 0;
    }
    const Eigen::Matrix3Xf& mesh = pending[next_picture++];
    const Eigen::Matrix3Xf v = mesh * scene.sub->positions_t;
    const Eigen::Matrix3Xf nrm = scene.sub->Normals(mesh, v);
    out.seconds_mesh += SecondsSince(tm);
    tm = Clock::now();
    renderer.Submit(v, nrm, scene.camera);
    out.seconds_render += SecondsSince(tm);
    in_flight.push_back(static_cast<int>(pending.size()));
    ++out.pictures_drawn;
  };
  submit_next();
  for (int n = 0; !in_flight.empty();) {
    submit_next();
    const auto tm = Clock::now();
    renderer.Collect(&rgb);
    out.seconds_render += SecondsSince(tm);
    const int pictures = in_flight.front();
    in_flight.pop_front();
    auto b = blur.try_emplace(pictures, bytes, pictures).first;
    if (!b->second.Add(rgb)) continue;
    const std::vector<uint8_t>& frame = b->second.frame();
    if (n == 0) out.coverage = metrics::FaceCoverage(frame, scene.renderer.background);
    out.touches_border |= metrics::TouchesFrameBorder(frame, w, h, scene.renderer.background);
    writer.Add(frame);  // encoded on the writer's thread; its time is counted there
    if (n % std::max(1, frames / 8) == 0 && strip.size() < 8) {
      strip.push_back(frame);
      char cap[32];
      std::snprintf(cap, sizeof cap, "%.2f s", n / static_cast<double>(scene.video.fps));
      strip_captions.push_back(cap);
    }
    ++n;
  }
  out.subframes = frames * sub_per_frame;
  writer.Finish();
  out.seconds_encode = writer.seconds();
  WriteFileAtomically(filmstrip, ImageGridPng(strip, strip_captions, w, h, 8, 4));
  return out;
}

}  // namespace facestudy::stimulus_set
