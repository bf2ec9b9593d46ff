#include "stimuli/build/stimulus_set.h"

#include <cairo.h>
#include <stb_image.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <fstream>
#include <mutex>
#include <thread>
#include "facestudy/formats/ground_truth.h"
#include "facestudy/formats/stimulus_manifest.h"

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/progress.h"
#include "facestudy/common/version.h"
#include "stimuli/metrics/stimulus_metrics.h"
#include "stimuli/mocap/marker_file.h"
#include "stimuli/model/gltf_export.h"
#include "stimuli/model/obj.h"
#include "stimuli/model/subdivision.h"
#include "stimuli/render/offscreen_renderer.h"
#include "stimuli/retarget/retarget.h"
#include "stimuli/solve/evaluate.h"
#include "stimuli/solve/technique_b.h"
#include "stimuli/solve/weights_file.h"
#include "stimuli/video/h264_writer.h"

namespace facestudy::build {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Texture {
  std::vector<uint8_t> rgba;
  int width = 1, height = 1;
};

Texture LoadTexture(const model::BlendshapeModel& m) {
  Texture t;
  if (m.texture.empty()) {
    t.rgba = {200, 160, 140, 255};
    return t;
  }
  int n = 0;
  unsigned char* p = stbi_load(m.texture.c_str(), &t.width, &t.height, &n, 4);
  if (!p) throw InputError(m.texture.string(), 0, "is not a readable PNG");
  t.rgba.assign(p, p + static_cast<size_t>(t.width) * t.height * 4);
  stbi_image_free(p);
  return t;
}

// Per-vertex UVs (2 x V): the first UV each vertex is used with.
Eigen::Matrix2Xf VertexUvs(const model::TriangleMesh& m) {
  Eigen::Matrix2Xf uv = Eigen::Matrix2Xf::Constant(2, m.vertex_count(), 0.5f);
  if (m.uvs.cols() == 0) return uv;
  for (int f = 0; f < m.face_count(); ++f)
    for (int k = 0; k < 3; ++k) uv.col(m.faces(k, f)) = m.uvs.col(m.face_uvs(k, f)).cast<float>();
  return uv;
}

// A grid of RGB images with captions, as PNG bytes (cairo).
std::string Sheet(const std::vector<std::vector<uint8_t>>& images,
                  const std::vector<std::string>& captions, int w, int h, int columns,
                  int scale_down) {
  const int tw = w / scale_down, th = h / scale_down, caption = 18;
  const int rows = static_cast<int>((images.size() + columns - 1) / columns);
  cairo_surface_t* s =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, columns * tw, rows * (th + caption));
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  for (size_t i = 0; i < images.size(); ++i) {
    cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, tw, th);
    cairo_surface_flush(img);
    unsigned char* d = cairo_image_surface_get_data(img);
    const int stride = cairo_image_surface_get_stride(img);
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x) {
        unsigned sum[3] = {0, 0, 0};
        for (int yy = 0; yy < scale_down; ++yy)
          for (int xx = 0; xx < scale_down; ++xx)
            for (int c = 0; c < 3; ++c)
              sum[c] +=
                  images[i]
                        [(static_cast<size_t>(y * scale_down + yy) * w + x * scale_down + xx) * 3 +
                         c];
        const unsigned q = static_cast<unsigned>(scale_down * scale_down);
        uint32_t* px = reinterpret_cast<uint32_t*>(d + y * stride) + x;
        *px = (sum[0] / q) << 16 | (sum[1] / q) << 8 | (sum[2] / q);
      }
    cairo_surface_mark_dirty(img);
    const int cx = static_cast<int>(i % columns) * tw,
              cy = static_cast<int>(i / columns) * (th + caption);
    cairo_set_source_surface(cr, img, cx, cy);
    cairo_paint(cr);
    cairo_surface_destroy(img);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    cairo_move_to(cr, cx + 4, cy + th + 13);
    cairo_show_text(cr, captions[i].c_str());
  }
  cairo_destroy(cr);
  std::string png;
  cairo_surface_write_to_png_stream(
      s,
      [](void* c, const unsigned char* data, unsigned int len) {
        static_cast<std::string*>(c)->append(reinterpret_cast<const char*>(data), len);
        return CAIRO_STATUS_SUCCESS;
      },
      &png);
  cairo_surface_destroy(s);
  return png;
}

// Fraction of pixels that differ from the background (the face's share of the frame).
double Coverage(const std::vector<uint8_t>& rgb, const Eigen::Vector3f& bg) {
  long n = 0;
  const int b[3] = {int(std::lround(bg.x() * 255)), int(std::lround(bg.y() * 255)),
                    int(std::lround(bg.z() * 255))};
  for (size_t i = 0; i < rgb.size(); i += 3)
    n += std::abs(rgb[i] - b[0]) + std::abs(rgb[i + 1] - b[1]) + std::abs(rgb[i + 2] - b[2]) > 6;
  return static_cast<double>(n) / static_cast<double>(rgb.size() / 3);
}

// True when any pixel of the outermost row or column is not background.
bool TouchesBorder(const std::vector<uint8_t>& rgb, int w, int h, const Eigen::Vector3f& bg) {
  const int b[3] = {int(std::lround(bg.x() * 255)), int(std::lround(bg.y() * 255)),
                    int(std::lround(bg.z() * 255))};
  auto off = [&](int x, int y) {
    const size_t i = (static_cast<size_t>(y) * w + x) * 3;
    return std::abs(rgb[i] - b[0]) + std::abs(rgb[i + 1] - b[1]) + std::abs(rgb[i + 2] - b[2]) > 24;
  };
  for (int x = 0; x < w; ++x)
    if (off(x, 0) || off(x, h - 1)) return true;
  for (int y = 0; y < h; ++y)
    if (off(0, y) || off(w - 1, y)) return true;
  return false;
}

// Encodes a movie on a thread of its own, so that libx264 runs on the cycles the renderer
// leaves while it waits for llvmpipe's rasterizer. At most 4 frames wait; their buffers
// are reused. The encoder's first error is rethrown by Add or Finish.
class BackgroundEncoder {
 public:
  BackgroundEncoder(const fs::path& path, const video::H264Options& options)
      : writer_(path, options), thread_([this] { Run(); }) {}
  ~BackgroundEncoder() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  BackgroundEncoder(const BackgroundEncoder&) = delete;
  BackgroundEncoder& operator=(const BackgroundEncoder&) = delete;

  // Queues a copy of `rgb` (width x height x 3, rows top-down); waits while 4 are queued.
  void Add(const std::vector<uint8_t>& rgb) {
    std::vector<uint8_t> b;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [&] { return queue_.size() < 4 || error_; });
      if (error_) std::rethrow_exception(error_);
      if (!spare_.empty()) b = std::move(spare_.back()), spare_.pop_back();
    }
    b.assign(rgb.begin(), rgb.end());  // copied without holding the encoder up
    std::lock_guard<std::mutex> lock(mu_);
    queue_.push_back(std::move(b));
    cv_.notify_all();
  }
  // Encodes what is queued, flushes and renames the movie (H264Mp4Writer::Finish).
  void Finish() {
    std::unique_lock<std::mutex> lock(mu_);
    finishing_ = true;
    cv_.notify_all();
    cv_.wait(lock, [&] { return finished_ || error_; });
    if (error_) std::rethrow_exception(error_);
  }
  // Seconds the encoder thread spent in libx264 and the muxer.
  double seconds() const {
    std::lock_guard<std::mutex> lock(mu_);
    return seconds_;
  }

 private:
  void Run() {
    try {
      while (true) {
        std::vector<uint8_t> b;
        {
          std::unique_lock<std::mutex> lock(mu_);
          cv_.wait(lock, [&] { return stop_ || finishing_ || !queue_.empty(); });
          if (stop_) return;
          if (queue_.empty()) break;  // finishing, all encoded
          b = std::move(queue_.front());
          queue_.pop_front();
          cv_.notify_all();
        }
        const auto t = Clock::now();
        writer_.Add(b);
        const double dt = Since(t);
        std::lock_guard<std::mutex> lock(mu_);
        seconds_ += dt;
        spare_.push_back(std::move(b));
      }
      const auto t = Clock::now();
      writer_.Finish();
      const double dt = Since(t);
      std::lock_guard<std::mutex> lock(mu_);
      seconds_ += dt;
      finished_ = true;
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu_);
      error_ = std::current_exception();
    }
    cv_.notify_all();
  }

  video::H264Mp4Writer writer_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::vector<uint8_t>> queue_;                    // guarded by mu_
  std::vector<std::vector<uint8_t>> spare_;                   // guarded by mu_
  bool stop_ = false, finishing_ = false, finished_ = false;  // guarded by mu_
  std::exception_ptr error_;                                  // guarded by mu_
  double seconds_ = 0;                                        // guarded by mu_
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace

std::string StimulusSetSummary::BriefReport() const {
  char b[512];
  std::snprintf(b, sizeof b,
                "%d expressions, %d movies, %d frames in %.1f s (solve %.2f s; summed over %d "
                "render threads: mesh %.2f s, render %.2f s, encode %.2f s)\n"
                "renderer: %s",
                expressions, movies, frames, seconds_total, seconds_solve, render_threads,
                seconds_mesh, seconds_render, seconds_encode, renderer.c_str());
  return b;
}

StimulusSetOptions ActorsStimulusOptions(const fs::path& actors) {
  StimulusSetOptions o;
  o.basis = actors / "mocap" / "basis";
  o.takes = actors / "mocap" / "takes";
  o.model = actors / "scan";
  if (fs::exists(actors / "ground_truth.json")) o.ground_truth = actors / "ground_truth.json";
  return o;
}

render::Camera StimulusCamera() {
  render::Camera cam;
  cam.vertical_fov_deg = 16.0f;
  cam.target = Eigen::Vector3f(0, -4, 0);
  return cam;
}

StimulusSetSummary BuildStimulusSet(const StimulusSetOptions& o, const fs::path& out_dir) {
  const auto t_start = Clock::now();
  StimulusSetSummary sum;
  // Inputs first: every problem with them is found before anything is rendered.
  std::vector<std::string> warnings;
  const model::BlendshapeModel scan = model::ReadObjFolder(o.model, &warnings);
  std::vector<std::string> mocap_aus;
  for (const auto& [label, path] : solve::ListAuRecordings(o.basis)) mocap_aus.push_back(label);
  solve::BasisOptions bo;
  bo.aus = o.aus.empty() ? solve::CommonBasis(scan.labels, mocap_aus) : o.aus;
  if (bo.aus.empty())
    throw InputError(o.model.string(), 0, "shares no AU label with the basis " + o.basis.string());
  const solve::MarkerBasis basis = solve::BuildMarkerBasis(o.basis, bo);
  const retarget::Rig rig_a = retarget::RigForAus(scan, basis.aus, o.model.string());
  const int blink_scan = scan.Find("AU45");
  std::vector<fs::path> takes;
  if (!fs::is_directory(o.takes)) throw InputError(o.takes.string(), 0, "is not a folder");
  for (const auto& e : fs::directory_iterator(o.takes)) {
    try {
      mocap::MarkerFormatOf(e.path());
      takes.push_back(e.path());
    } catch (const InputError&) {
    }
  }
  std::sort(takes.begin(), takes.end());
  if (takes.empty()) throw InputError(o.takes.string(), 0, "has no takes (.c3d, .trc, .csv)");
  std::map<std::string, std::string> names;  // file stem -> expression name
  if (!o.ground_truth.empty())
    for (const auto& r : formats::ReadGroundTruth(o.ground_truth).recordings)
      names[fs::path(r.file).stem().string()] = r.name;

  AtomicFolder folder(out_dir);
  const fs::path root = folder.staging();
  fs::create_directories(root / "weights");
  fs::create_directories(root / "pictures");
  fs::create_directories(root / "gltf");

  render::RendererOptions ro;
  ro.width = o.width, ro.height = o.height, ro.msaa_samples = o.msaa_samples;
  ro.per_vertex_lighting = !o.per_pixel_lighting;
  const model::LoopSubdivision sub =
      model::MakeLoopSubdivision(scan.neutral.faces, scan.neutral.vertex_count());
  const Texture tex = LoadTexture(scan);
  const Eigen::Matrix2Xf uv = VertexUvs(scan.neutral) * sub.uvs_t;
  const render::Camera cam = StimulusCamera();

  // Contact sheet: neutral and every shape at full weight.
  {
    render::OffscreenRenderer renderer(ro);
    sum.renderer = renderer.driver();
    renderer.SetMesh(sub.faces, uv, tex.rgba, tex.width, tex.height);
    std::vector<uint8_t> rgb;
    auto draw = [&](const Eigen::Matrix3Xf& base) {
      const Eigen::Matrix3Xf v = base * sub.positions_t;
      renderer.Render(v, render::VertexNormals(v, sub.faces), cam, &rgb);
    };
    std::vector<std::vector<uint8_t>> images;
    std::vector<std::string> captions{"neutral"};
    draw(scan.neutral.vertices.cast<float>());
    images.push_back(rgb);
    for (int k = 0; k < scan.shape_count(); ++k) {
      draw((scan.neutral.vertices + scan.deltas[k]).cast<float>());
      images.push_back(rgb);
      captions.push_back(scan.labels[k]);
    }
    WriteFileAtomically(root / "pictures" / "contact_sheet.png",
                        Sheet(images, captions, o.width, o.height, 8, 4));
  }

  formats::StimulusManifest manifest;
  manifest.generator = std::string("facestudy stimuli ") + kVersion;
  manifest.fps = o.fps, manifest.width = o.width, manifest.height = o.height;
  manifest.renderer = sum.renderer;
  manifest.lighting = o.per_pixel_lighting ? "Blinn per pixel" : "Blinn per vertex";
  manifest.basis = basis.aus;
  manifest.motion_blur_subframes = 4;
  video::H264Options vo;
  vo.width = o.width, vo.height = o.height, vo.fps = o.fps;
  const Eigen::Vector3f bg = ro.background;

  // Each take: decompositions, technique B's rig, head motion (fast, on this thread).
  struct Take {
    std::string stem, name;
    fs::path path;
    solve::Decomposition a, b;
    solve::TechniqueB tb;
    retarget::Rig rig_b;
    std::vector<Eigen::Isometry3d> motion;
    double rate_hz = 0, head_speed = 0;
    int frames = 0, sub_per_frame = 1;
  };
  std::vector<Take> jobs_in;
  // The texture as the PNG file it is, embedded in every glTF.
  std::string png;
  if (!scan.texture.empty()) {
    std::ifstream tin(scan.texture, std::ios::binary);
    png.assign(std::istreambuf_iterator<char>(tin), {});
  }
  for (const fs::path& path : takes) {
    Take tk;
    tk.path = path;
    tk.stem = path.stem().string();
    tk.name = names.count(tk.stem) && !names[tk.stem].empty() ? names[tk.stem] : tk.stem;
    auto t0 = Clock::now();
    const solve::AlignedTake take =
        solve::AlignTake(mocap::ReadMarkerFile(path), path.string(), basis.reference, {});
    solve::CheckSameMarkers(basis, take);
    tk.a = solve::Decompose(basis.B, basis.aus, take, {});
    tk.tb = solve::MakeTechniqueB(basis, take, tk.a);
    tk.b = solve::Decompose(tk.tb.B, tk.tb.labels, take, {});
    sum.seconds_solve += Since(t0);
    tk.rate_hz = take.rate_hz;
    if (tk.name == o.plot_expression)
      sum.plot_a = tk.a, sum.plot_b = tk.b, sum.plot_rate_hz = take.rate_hz;
    solve::WriteWeightsCsv(tk.a, take.rate_hz, root / "weights" / (tk.stem + "_A.csv"));
    solve::WriteWeightsCsv(tk.b, take.rate_hz, root / "weights" / (tk.stem + "_B.csv"));
    solve::WriteHeadPoseCsv(take.head_to_lab, take.rate_hz,
                            root / "weights" / (tk.stem + "_head_pose.csv"));
    // Technique B's rig: the compound peak shape on the scan model, and the blink.
    tk.rig_b.neutral = rig_a.neutral;
    Eigen::Matrix3Xf compound = Eigen::Matrix3Xf::Zero(3, rig_a.neutral.cols());
    for (size_t k = 0; k < rig_a.deltas.size(); ++k)
      compound +=
          static_cast<float>(tk.tb.peak_weights[static_cast<Eigen::Index>(k)]) * rig_a.deltas[k];
    tk.rig_b.deltas.push_back(compound);
    if (tk.tb.labels.size() > 1 && blink_scan >= 0)
      tk.rig_b.deltas.push_back(scan.deltas[blink_scan].cast<float>());
    // Rigid head motion: relative to frame 0, about the face centre of the neutral start.
    Eigen::Vector3d centre_head = Eigen::Vector3d::Zero();
    for (int m = 0; m < take.markers(); ++m)
      centre_head += take.neutral.segment<3>(3 * m) / take.markers();
    const Eigen::Vector3d centre_lab = take.head_to_lab.front() * centre_head;
    tk.motion = retarget::ModelHeadMotion(take.head_to_lab, centre_lab);
    tk.head_speed = metrics::HeadSpeedMmPerS(tk.motion, take.rate_hz);
    tk.sub_per_frame = static_cast<int>(std::lround(take.rate_hz / o.fps));
    tk.frames = take.frames() / tk.sub_per_frame;
    // glTF 2.0 of both techniques: mesh, morph targets, weight and head animation.
    model::GltfAnimation ga;
    for (int f = 0; f < take.frames(); ++f) ga.times_s.push_back(f / take.rate_hz);
    ga.head = tk.motion;
    ga.weights = tk.a.weights;
    model::WriteGlb(root / "gltf" / (tk.stem + "_A.glb"), scan.neutral, basis.aus, rig_a.deltas, ga,
                    png, tk.name + " (A)");
    ga.weights = tk.b.weights;
    std::vector<std::string> b_names{"peak"};
    if (tk.rig_b.deltas.size() > 1) b_names.push_back("AU45");
    model::WriteGlb(root / "gltf" / (tk.stem + "_B.glb"), scan.neutral, b_names, tk.rig_b.deltas,
                    ga, png, tk.name + " (B)");
    jobs_in.push_back(std::move(tk));
  }

  // The movies: one job per take and technique, on `threads` workers, each with its own
  // EGL context (llvmpipe's vertex work runs on the thread that draws, so two contexts
  // keep two cores busy). Output does not depend on which worker renders a movie.
  struct Movie {
    double coverage = 0, mesh_difference = 0, residual = 0;
    bool leaves = false;
    double seconds_mesh = 0, seconds_render = 0, seconds_encode = 0;
  };
  const int n_jobs = static_cast<int>(2 * jobs_in.size());
  std::vector<Movie> movies_out(static_cast<size_t>(n_jobs));
  std::vector<char> done(static_cast<size_t>(n_jobs), 0);
  std::mutex mu;
  std::condition_variable cv;
  std::atomic<int> next_job{0};
  auto render_movie = [&](render::OffscreenRenderer& renderer, int job) {
    const Take& tk = jobs_in[static_cast<size_t>(job / 2)];
    const bool is_a = job % 2 == 0;
    const char* technique = is_a ? "A" : "B";
    Movie& out = movies_out[static_cast<size_t>(job)];
    const std::string file = tk.stem + "_" + technique + ".mp4";
    BackgroundEncoder writer(root / file, vo);
    std::vector<uint16_t> acc(static_cast<size_t>(o.width) * o.height * 3);
    std::vector<uint8_t> frame(acc.size()), rgb;
    std::vector<std::vector<uint8_t>> strip;
    std::vector<std::string> strip_captions;
    metrics::MeshDifference diff;
    // Sub-frame f + 1 is drawn while f is still being rasterized (Submit / Collect).
    auto submit = [&](int f) {
      auto tm = Clock::now();
      Eigen::Matrix3Xf mesh =
          retarget::Pose(is_a ? rig_a : tk.rig_b, (is_a ? tk.a : tk.b).weights.col(f));
      if (is_a) diff.Add(mesh, retarget::Pose(tk.rig_b, tk.b.weights.col(f)));
      const Eigen::Matrix3f r = tk.motion[static_cast<size_t>(f)].linear().cast<float>();
      const Eigen::Vector3f t = tk.motion[static_cast<size_t>(f)].translation().cast<float>();
      mesh = (r * mesh).colwise() + t;
      const Eigen::Matrix3Xf v = mesh * sub.positions_t;
      const Eigen::Matrix3Xf nrm = render::VertexNormals(v, sub.faces);
      out.seconds_mesh += Since(tm);
      tm = Clock::now();
      renderer.Submit(v, nrm, cam);
      out.seconds_render += Since(tm);
    };
    const int subframes = tk.frames * tk.sub_per_frame;
    if (subframes > 0) submit(0);
    for (int f = 0; f < subframes; ++f) {
      if (f + 1 < subframes) submit(f + 1);
      auto tm = Clock::now();
      renderer.Collect(&rgb);
      out.seconds_render += Since(tm);
      if (f % tk.sub_per_frame == 0) std::fill(acc.begin(), acc.end(), 0);
      for (size_t i = 0; i < acc.size(); ++i) acc[i] += rgb[i];
      if (f % tk.sub_per_frame != tk.sub_per_frame - 1) continue;
      const int n = f / tk.sub_per_frame;
      for (size_t i = 0; i < acc.size(); ++i)
        frame[i] = static_cast<uint8_t>((acc[i] + tk.sub_per_frame / 2) / tk.sub_per_frame);
      if (n == 0) out.coverage = Coverage(frame, bg);
      out.leaves |= TouchesBorder(frame, o.width, o.height, bg);
      writer.Add(frame);  // encoded on the writer's thread; its time is counted there
      if (n % std::max(1, tk.frames / 8) == 0 && strip.size() < 8) {
        strip.push_back(frame);
        char cap[32];
        std::snprintf(cap, sizeof cap, "%.2f s", n / static_cast<double>(o.fps));
        strip_captions.push_back(cap);
      }
    }
    writer.Finish();
    out.seconds_encode = writer.seconds();
    WriteFileAtomically(root / "pictures" / (tk.stem + "_" + technique + "_filmstrip.png"),
                        Sheet(strip, strip_captions, o.width, o.height, 8, 4));
    const Eigen::VectorXd& res = (is_a ? tk.a : tk.b).residual_mm;
    out.residual =
        std::sqrt(res.squaredNorm() / static_cast<double>(std::max<Eigen::Index>(1, res.size())));
    if (is_a) out.mesh_difference = diff.Mean();
  };
  // llvmpipe already rasterizes on every core: on 2 cores a second context only adds
  // contention (measured: 10.9 s against 9.7 s for one take), so one context per two cores.
  const int cores = static_cast<int>(std::max(2u, std::thread::hardware_concurrency()));
  const int threads =
      std::max(1, std::min({o.render_threads > 0 ? o.render_threads : cores / 2, n_jobs, 4}));
  sum.render_threads = threads;
  std::vector<std::thread> workers;
  std::exception_ptr error;  // the first failure (guarded by mu); the others then stop
  auto fail = [&](std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mu);
    if (!error) error = e;
    next_job = n_jobs;
    cv.notify_all();
  };
  for (int w = 0; w < threads; ++w)
    workers.emplace_back([&]() {
      try {
        render::OffscreenRenderer renderer(ro);
        renderer.SetMesh(sub.faces, uv, tex.rgba, tex.width, tex.height);
        for (int job; (job = next_job++) < n_jobs;) {
          render_movie(renderer, job);
          std::lock_guard<std::mutex> lock(mu);
          done[static_cast<size_t>(job)] = 1;
          cv.notify_all();
        }
      } catch (...) {
        fail(std::current_exception());
      }
    });
  auto join_all = [&]() {
    for (auto& t : workers)
      if (t.joinable()) t.join();
  };
  struct Joiner {
    std::function<void()> join;
    ~Joiner() { join(); }
  } joiner{join_all};

  Progress progress("stimuli", static_cast<int>(jobs_in.size()), o.quiet);
  for (size_t k = 0; k < jobs_in.size(); ++k) {
    {
      std::unique_lock<std::mutex> lock(mu);
      cv.wait(lock, [&] { return (done[2 * k] && done[2 * k + 1]) || error; });
      if (error) {
        const std::exception_ptr e = error;
        lock.unlock();
        join_all();
        std::rethrow_exception(e);
      }
    }
    const Take& tk = jobs_in[k];
    const Movie& ma = movies_out[2 * k];
    const Movie& mb = movies_out[2 * k + 1];
    for (const Movie* m : {&ma, &mb}) {
      sum.seconds_mesh += m->seconds_mesh, sum.seconds_render += m->seconds_render,
          sum.seconds_encode += m->seconds_encode;
      ++sum.movies;
      sum.frames += tk.frames;
    }
    formats::ManifestExpression e;
    e.name = tk.name;
    e.gltf_a = "gltf/" + tk.stem + "_A.glb", e.gltf_b = "gltf/" + tk.stem + "_B.glb";
    e.take = fs::relative(tk.path, o.takes).string();
    e.frames = tk.frames;
    e.duration_s = tk.frames / static_cast<double>(o.fps);
    e.head_speed_mm_s = tk.head_speed;
    e.mesh_difference_mm = ma.mesh_difference;
    e.movie_a = tk.stem + "_A.mp4", e.movie_b = tk.stem + "_B.mp4";
    e.residual_mm_rms_a = ma.residual, e.residual_mm_rms_b = mb.residual;
    e.face_coverage_a = ma.coverage, e.face_coverage_b = mb.coverage;
    e.touches_border = ma.leaves || mb.leaves;
    e.peak_frame_120hz = tk.tb.peak_frame;
    e.weights_a = "weights/" + tk.stem + "_A.csv", e.weights_b = "weights/" + tk.stem + "_B.csv";
    e.head_pose = "weights/" + tk.stem + "_head_pose.csv";
    manifest.expressions.push_back(e);
    ++sum.expressions;
    progress.Step(tk.name);
  }
  progress.Finish();
  formats::WriteStimulusManifest(manifest, root / "manifest.json");
  folder.Commit();
  sum.seconds_total = Since(t_start);
  return sum;
}

}  // namespace facestudy::build
