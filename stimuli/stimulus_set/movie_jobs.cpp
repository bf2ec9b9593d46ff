#include "stimuli/stimulus_set/movie_jobs.h"

#include "stimuli/model/mesh.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "facestudy/common/atomic_output.h"
#include "stimuli/metrics/stimulus_metrics.h"
#include "stimuli/render/motion_blur.h"
#include "stimuli/video/background_encoder.h"

namespace facestudy::stimulus_set {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// One movie: sub-frame f + 1 is drawn while f is still being rasterized (Submit /
// Collect); each movie frame averages its sub-frames and is encoded on its own thread.
MovieResult RenderMovie(const MovieScene& scene, render::OffscreenRenderer& renderer,
                        const TakeJob& tk, bool is_a, const fs::path& root) {
  const char* technique = is_a ? "A" : "B";
  const int w = scene.video.width, h = scene.video.height;
  MovieResult out;
  video::BackgroundEncoder writer(root / (tk.stem + "_" + technique + ".mp4"), scene.video);
  render::MotionBlur blur(static_cast<size_t>(w) * h * 3, tk.sub_per_frame);
  std::vector<uint8_t> rgb;
  std::vector<std::vector<uint8_t>> strip;
  std::vector<std::string> strip_captions;
  metrics::MeshDifference diff;
  const solve::Decomposition& d = is_a ? tk.solved.a : tk.solved.b;
  auto submit = [&](int f) {
    auto tm = Clock::now();
    Eigen::Matrix3Xf mesh = retarget::Pose(is_a ? scene.rig_a : tk.rig_b, d.weights.col(f));
    if (is_a) diff.Add(mesh, retarget::Pose(tk.rig_b, tk.solved.b.weights.col(f)));
    const Eigen::Isometry3d& m = tk.motion[static_cast<size_t>(f)];
    mesh = (m.linear().cast<float>() * mesh).colwise() + m.translation().cast<float>();
    const Eigen::Matrix3Xf v = mesh * scene.sub->positions_t;
    const Eigen::Matrix3Xf nrm = scene.sub->Normals(mesh, v);
    out.seconds_mesh += Since(tm);
    tm = Clock::now();
    renderer.Submit(v, nrm, scene.camera);
    out.seconds_render += Since(tm);
  };
  const int subframes = tk.frames * tk.sub_per_frame;
  if (subframes > 0) submit(0);
  for (int f = 0, n = 0; f < subframes; ++f) {
    if (f + 1 < subframes) submit(f + 1);
    const auto tm = Clock::now();
    renderer.Collect(&rgb);
    out.seconds_render += Since(tm);
    if (!blur.Add(rgb)) continue;
    const std::vector<uint8_t>& frame = blur.frame();
    if (n == 0) out.coverage = metrics::FaceCoverage(frame, scene.renderer.background);
    out.touches_border |= metrics::TouchesFrameBorder(frame, w, h, scene.renderer.background);
    writer.Add(frame);  // encoded on the writer's thread; its time is counted there
    if (n % std::max(1, tk.frames / 8) == 0 && strip.size() < 8) {
      strip.push_back(frame);
      char cap[32];
      std::snprintf(cap, sizeof cap, "%.2f s", n / static_cast<double>(scene.video.fps));
      strip_captions.push_back(cap);
    }
    ++n;
  }
  writer.Finish();
  out.seconds_encode = writer.seconds();
  WriteFileAtomically(root / "pictures" / (tk.stem + "_" + technique + "_filmstrip.png"),
                      ImageGridPng(strip, strip_captions, w, h, 8, 4));
  const Eigen::VectorXd& res = d.residual_mm;
  out.residual =
      std::sqrt(res.squaredNorm() / static_cast<double>(std::max<Eigen::Index>(1, res.size())));
  if (is_a) out.mesh_difference = diff.Mean();
  return out;
}

}  // namespace

void RenderMovies(const MovieScene& scene, const std::vector<TakeJob>& takes, const fs::path& root,
                  int threads,
                  const std::function<void(size_t, const MovieResult&, const MovieResult&)>& done) {
  const int n_jobs = static_cast<int>(2 * takes.size());
  std::vector<MovieResult> results(static_cast<size_t>(n_jobs));
  std::vector<char> finished(static_cast<size_t>(n_jobs), 0);
  std::mutex mu;
  std::condition_variable cv;
  std::atomic<int> next_job{0};
  std::exception_ptr error;  // the first failure (guarded by mu); the others then stop
  std::vector<std::thread> workers;
  for (int w = 0; w < threads; ++w)
    workers.emplace_back([&]() {
      try {
        render::OffscreenRenderer renderer(scene.renderer);
        renderer.SetMesh(scene.sub->faces, scene.uv, scene.texture.rgba, scene.texture.width,
                         scene.texture.height);
        for (int job; (job = next_job++) < n_jobs;) {
          results[static_cast<size_t>(job)] =
              RenderMovie(scene, renderer, takes[static_cast<size_t>(job / 2)], job % 2 == 0, root);
          std::lock_guard<std::mutex> lock(mu);
          finished[static_cast<size_t>(job)] = 1;
          cv.notify_all();
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        next_job = n_jobs;
        cv.notify_all();
      }
    });
  struct Joiner {
    std::vector<std::thread>& threads;
    ~Joiner() {
      for (auto& t : threads)
        if (t.joinable()) t.join();
    }
  } joiner{workers};
  try {
    for (size_t k = 0; k < takes.size(); ++k) {
      {
        std::unique_lock<std::mutex> lock(mu);
        cv.wait(lock, [&] { return (finished[2 * k] && finished[2 * k + 1]) || error; });
        if (error) break;
      }
      done(k, results[2 * k], results[2 * k + 1]);
    }
  } catch (...) {
    next_job = n_jobs;  // the workers stop after their current movie; Joiner waits for them
    throw;
  }
  for (auto& t : workers) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace facestudy::stimulus_set
