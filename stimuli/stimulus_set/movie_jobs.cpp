#include "stimuli/stimulus_set/movie_jobs.h"

#include "stimuli/model/mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/stopwatch.h"
#include "media/background_encoder.h"
#include "stimuli/metrics/stimulus_metrics.h"
#include "stimuli/render/motion_blur.h"
#include "stimuli/stimulus_set/drawn_face.h"
#include "stimuli/stimulus_set/mesh_movie.h"
#include "stimuli/stimulus_set/render_workers.h"

namespace facestudy::stimulus_set {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// How far each eye is shut at sub-frame f (2, 0..1): its blink's weight in `w` (K x F,
// technique t's weights of take `tk`).
Eigen::Vector2d Closure(const MovieScene& scene, const TakeJob& tk, Technique t,
                        const Eigen::MatrixXd& w, int f) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (int s = 0; s < 2; ++s) {
    const int row = t == Technique::kB ? (w.rows() > 1 ? 1 : -1) : tk.BlinkRowsA(scene)[s];
    if (row >= 0 && row < w.rows()) c[s] = w(row, f);
  }
  return c;
}

// Sub-frame f of technique `t`'s movie of take `tk` (3 x V, mm, model frame): its rig
// posed by the weights, the lids sealed as they close, the eyes and lids following the
// gaze, moved by the head motion.
Eigen::Matrix3Xf TakeMesh(const MovieScene& scene, const TakeJob& tk, Technique t, int f) {
  const solve::Decomposition& d = tk.Weights(t);
  const retarget::Rig& rig = t == Technique::kB ? tk.rig_b : tk.RigA(scene);
  Eigen::Matrix3Xf mesh = retarget::Pose(rig, d.weights.col(f));
  const Eigen::Vector2d closure = Closure(scene, tk, t, d.weights, f);
  if (scene.seal.valid()) SealLids(scene.seal, closure, mesh);
  if (scene.eye_rig.valid() && f < tk.gaze.cols()) {
    if (scene.lids.valid()) FollowLids(scene.lids, tk.gaze.col(f), closure, mesh);
    RotateEyes(scene.eye_rig, tk.gaze.col(f), mesh);
  }
  const Eigen::Isometry3d& m = tk.motion[static_cast<size_t>(f)];
  return (m.linear().cast<float>() * mesh).colwise() + m.translation().cast<float>();
}

// Technique `t`'s movie of take `tk` (TakeMesh), with A's mesh difference to B.
MovieResult RenderMovie(const MovieScene& scene, render::OffscreenRenderer& renderer,
                        const TakeJob& tk, Technique t, const fs::path& root) {
  const std::string stem = tk.stem + "_" + TechniqueName(t);
  const bool is_a = t == Technique::kA;
  metrics::MeshDifference diff;
  auto mesh_at = [&](int f) {
    if (is_a)
      diff.Add(retarget::Pose(tk.RigA(scene), tk.solved.a.weights.col(f)),
               retarget::Pose(tk.rig_b, tk.solved.b.weights.col(f)));
    return TakeMesh(scene, tk, t, f);
  };
  MovieResult out =
      RenderMeshMovie(scene, renderer, tk.frames, tk.sub_per_frame, mesh_at, tk.sound,
                      root / (stem + ".mp4"), root / "pictures" / (stem + "_filmstrip.png"));
  const Eigen::VectorXd& res = tk.Weights(t).residual_mm;
  out.residual =
      std::sqrt(res.squaredNorm() / static_cast<double>(std::max<Eigen::Index>(1, res.size())));
  if (is_a) out.mesh_difference = diff.Mean();
  return out;
}

// The face's pixels' extent in `rgb` (w x h x 3), in pixels from the image centre: the
// largest of left, right, up and down over the half width or height less `margin`; 0
// for an empty frame.
double ExtentRatio(const std::vector<uint8_t>& rgb, int w, int h, const Eigen::Vector3f& bg,
                   int margin) {
  double worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = &rgb[(static_cast<size_t>(y) * w + x) * 3];
      const double d = std::abs(p[0] - bg.x() * 255) + std::abs(p[1] - bg.y() * 255) +
                       std::abs(p[2] - bg.z() * 255);
      if (d <= 6) continue;
      const double dx = std::abs(x + 0.5 - w / 2.0) / (w / 2.0 - margin);
      const double dy = std::abs(y + 0.5 - h / 2.0) / (h / 2.0 - margin);
      worst = std::max({worst, dx, dy});
    }
  return worst;
}

}  // namespace

render::Camera FrameTake(const MovieScene& scene, const TakeJob& tk,
                         render::OffscreenRenderer& renderer, double* scale) {
  const int w = scene.video.width, h = scene.video.height, step = 4 * tk.sub_per_frame;
  const int subframes = tk.frames * tk.sub_per_frame;
  std::vector<uint8_t> rgb;
  // The face's largest extent over the sampled frames from `cam` (ExtentRatio).
  auto extent = [&](const render::Camera& cam) {
    double worst = 0;
    for (int f = 0; f < subframes;
         f = f + 1 == subframes ? subframes : std::min(f + step, subframes - 1)) {
      const Eigen::Matrix3Xf mesh = TakeMesh(scene, tk, Technique::kA, f);
      const Eigen::Matrix3Xf v = mesh * scene.sub->positions_t;
      renderer.Render(v, scene.sub->Normals(mesh, v), cam, &rgb);
      worst = std::max(worst, ExtentRatio(rgb, w, h, scene.renderer.background, kFramingMarginPx));
    }
    return worst;
  };
  auto back = [](render::Camera cam, double k) {  // the clipping planes move with it
    cam.eye = cam.target + (cam.eye - cam.target) * static_cast<float>(k);
    cam.near_mm *= static_cast<float>(k), cam.far_mm *= static_cast<float>(k);
    return cam;
  };
  *scale = 1;
  if (subframes == 0) return scene.camera;
  // Seen from 3 times as far, a face that leaves the frame shows how far it goes
  // (projected sizes fall as 1 / distance about the target); then up to two rounds from
  // the camera itself, each 2 % farther than the overshoot it measured.
  constexpr double kProbe = 3;
  const double needed = kProbe * extent(back(scene.camera, kProbe));
  if (needed <= 1) return scene.camera;
  double k = needed * 1.02;
  for (int round = 0; round < 2; ++round) {
    const double worst = extent(back(scene.camera, k));
    if (worst <= 1) break;
    k *= worst * 1.02;
  }
  *scale = 1 / k;
  return back(scene.camera, k);
}

const solve::Decomposition& TakeJob::Weights(Technique t) const {
  return t == Technique::kA ? solved.a : t == Technique::kB ? solved.b : a_raw;
}

render::Camera RenderMovies(
    const MovieScene& scene, const std::vector<TakeJob>& takes, const fs::path& root, int workers,
    const std::function<void(size_t, const std::vector<MovieResult>&)>& done) {
  const size_t per_take = scene.techniques.size();
  const int n_jobs = static_cast<int>(per_take * takes.size());
  if (n_jobs == 0) {  // nothing to fork
    render::OffscreenRenderer renderer(scene.renderer);
    return FrameFace(scene, scene.neutral, kFaceCoverage, renderer);
  }
  std::vector<MovieResult> results(static_cast<size_t>(n_jobs));
  std::vector<char> finished(static_cast<size_t>(n_jobs), 0);
  size_t next_done = 0;
  // Each worker frames the neutral itself (the same camera in every one) and draws the
  // scene's mesh; the takes are reported in order as their last movie arrives.
  MovieScene framed = scene;
  auto start = [&](render::OffscreenRenderer& renderer) {
    framed.camera = FrameFace(scene, scene.neutral, kFaceCoverage, renderer);
    renderer.SetMesh(scene.sub->faces, scene.uv, scene.texture.rgba, scene.texture.width,
                     scene.texture.height);
    return framed.camera;
  };
  auto job = [&](render::OffscreenRenderer& renderer, int k) {
    const TakeJob& tk = takes[static_cast<size_t>(k) / per_take];
    if (!scene.frame_per_take)
      return RenderMovie(framed, renderer, tk, scene.techniques[static_cast<size_t>(k) % per_take],
                         root);
    MovieScene own = framed;  // the take's camera: the same for each of its techniques
    double scale = 1;
    own.camera = FrameTake(framed, tk, renderer, &scale);
    MovieResult r =
        RenderMovie(own, renderer, tk, scene.techniques[static_cast<size_t>(k) % per_take], root);
    r.framing_scale = scale;
    return r;
  };
  auto arrived = [&](int k, const MovieResult& r) {
    results[static_cast<size_t>(k)] = r;
    finished[static_cast<size_t>(k)] = 1;
    for (; next_done < takes.size(); ++next_done) {
      const auto first = finished.begin() + static_cast<long>(per_take * next_done);
      if (std::find(first, first + static_cast<long>(per_take), 0) !=
          first + static_cast<long>(per_take))
        break;
      const auto r0 = results.begin() + static_cast<long>(per_take * next_done);
      done(next_done, std::vector<MovieResult>(r0, r0 + static_cast<long>(per_take)));
    }
  };
  return RunRenderWorkers(scene.renderer, n_jobs, workers, start, job, arrived);
}

}  // namespace facestudy::stimulus_set
