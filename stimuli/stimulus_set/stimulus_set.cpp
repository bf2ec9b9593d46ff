#include "stimuli/stimulus_set/stimulus_set.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <thread>

#include "facestudy/common/ascii.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "facestudy/common/progress.h"
#include "facestudy/common/stopwatch.h"
#include "facestudy/common/version.h"
#include "facestudy/formats/ground_truth.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "facestudy/formats/weights_table.h"
#include "media/file_digest.h"
#include "stimuli/actors/face_model_input.h"
#include "stimuli/capture/capture_file.h"
#include "stimuli/metrics/stimulus_metrics.h"
#include "stimuli/mocap/marker_file.h"
#include "stimuli/model/gltf_export.h"
#include "stimuli/model/obj.h"
#include "stimuli/solve/take_file.h"
#include "stimuli/solve/weights_file.h"
#include "stimuli/stimulus_set/contact_sheet.h"
#include "stimuli/stimulus_set/drawn_face.h"
#include "stimuli/stimulus_set/movie_jobs.h"
#include "stimuli/stimulus_set/set_eyes.h"
#include "stimuli/stimulus_set/set_inputs.h"
#include "stimuli/stimulus_set/set_manifest.h"
#include "stimuli/stimulus_set/take_sound.h"

namespace facestudy::stimulus_set {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// What every take of the set shares: the inputs, the scene, the options, the texture
// (the PNG file embedded in every glTF) and the staging folder written into.
struct SetContext {
  const Inputs& in;
  const MovieScene& scene;
  const StimulusSetOptions& o;
  const std::string& png;
  const fs::path& root;
};

// What a solved take leaves to do: the weights and head pose files, technique
// B's rig, the movie frame count and the glTF of every technique rendered. `tk` holds the
// solutions and the model-frame head motion; `head_pose` (F, one per take frame at
// `rate_hz`) is what the head pose CSV records.
void FinishTake(const SetContext& c, double rate_hz,
                const std::vector<Eigen::Isometry3d>& head_pose, TakeJob& tk) {
  const Inputs& in = c.in;
  const StimulusSetOptions& o = c.o;
  const fs::path& root = c.root;
  const int frames = static_cast<int>(head_pose.size());
  tk.rate_hz = rate_hz;
  solve::WriteHeadPoseCsv(head_pose, rate_hz,
                          formats::HeadPosePathFor(root / "weights" / (tk.stem + ".csv")));
  const int blink = in.scan.Find("AU45");
  const Eigen::Matrix3Xf blink_delta =
      blink >= 0 ? in.scan.deltas[blink].cast<float>() : Eigen::Matrix3Xf();
  tk.rig_b = retarget::CompoundPeakRig(
      tk.RigA(c.scene), tk.solved.b_basis.peak_weights,
      tk.solved.b_basis.labels.size() > 1 && blink >= 0 ? &blink_delta : nullptr);
  tk.head_speed_mm_s = metrics::HeadSpeedMmPerS(tk.motion, rate_hz);
  tk.sub_per_frame = std::max(1, static_cast<int>(std::lround(rate_hz / kMovieFps)));
  tk.frames = frames / tk.sub_per_frame;
  // Per technique: the weights CSV and the glTF 2.0 (mesh, morph targets, weight and head
  // animation).
  model::GltfAnimation ga;
  for (int f = 0; f < frames; ++f) ga.times_s.push_back(f / rate_hz);
  ga.head = tk.motion;
  std::vector<std::string> b_names{"peak"};
  if (tk.rig_b.deltas.size() > 1) b_names.push_back("AU45");
  for (const Technique t : o.techniques) {
    const std::string name = TechniqueName(t);
    solve::WriteWeightsCsv(tk.Weights(t), rate_hz,
                           root / "weights" / (tk.stem + "_" + name + ".csv"));
    ga.weights = tk.Weights(t).weights;
    const bool b = t == Technique::kB;
    model::WriteGlb(root / "gltf" / (tk.stem + "_" + name + ".glb"), in.scan.neutral,
                    b ? b_names : (tk.aus_a.empty() ? in.basis.aus : tk.aus_a),
                    b ? tk.rig_b.deltas : tk.RigA(c.scene).deltas, ga, c.png,
                    tk.name + " (" + name + ")");
  }
}

// Whether the set renders technique `t`.
bool Renders(const StimulusSetOptions& o, Technique t) {
  return std::find(o.techniques.begin(), o.techniques.end(), t) != o.techniques.end();
}

// A capture's gaze as the eyes have it in the head (4 x F, retarget/eye_gaze.h); empty
// when the capture has none.
Eigen::Matrix4Xd HeadGaze(const capture::CaptureTake& take,
                          const std::vector<Eigen::Isometry3d>& head_pose) {
  if (take.gaze_frame == capture::GazeFrame::kNone) return {};
  Eigen::Matrix4Xd g(4, take.gaze_rad.cols());
  for (Eigen::Index f = 0; f < g.cols(); ++f)
    g.col(f) = take.gaze_frame == capture::GazeFrame::kHead
                   ? retarget::HeadGazeFromHead(take.gaze_rad.col(f))
                   : retarget::HeadGazeFromCamera(take.gaze_rad.col(f),
                                                  head_pose[static_cast<size_t>(f)].linear());
  return g;
}

// A take from a blendshape capture (stimuli/capture/): its AU weights drive the face's
// own shapes directly as technique A (capture::FaceShapeLabels: every shape of the face
// the capture has a channel for; no marker basis), B the peak shape and the blink
// (capture_solution.h), with the markers' zero-lag low-pass; the head motion since frame 0 in the
// model frame (the capture's face frame is the model's: x the actor's left, y up, z toward the
// camera), rotating about the model origin and moving as the captured head moved.
void SolveCaptureTake(const SetContext& c, const fs::path& path, TakeJob& tk,
                      StimulusSetSummary& sum) {
  const auto t0 = Clock::now();
  capture::CaptureFileOptions co;
  co.reading.lowpass = solve::AlignmentOptions().lowpass;
  co.face_shapes = c.o.aus.empty() ? c.in.scan.labels : c.o.aus;  // --aus: of those only
  co.unfiltered_a = Renders(c.o, Technique::kARaw);
  capture::CaptureFileSolution f = capture::SolveCaptureFile(path, co);
  tk.aus_a = f.solution.a.labels;
  tk.rig_a = retarget::RigForAus(c.in.scan, tk.aus_a, c.o.model.string());
  tk.blink_rows_a = retarget::BlinkRows(tk.aus_a);
  for (const auto& w : f.warnings) sum.warnings.push_back(path.string() + ": " + w);
  const capture::CaptureSolution& s = f.solution;
  tk.a_raw = std::move(f.a_raw);
  tk.capture_format = capture::CaptureFormatName(f.take.format);
  tk.capture_mapping = f.take.mapping;
  tk.solved.a = s.a;
  tk.solved.b = s.b;
  tk.solved.b_basis.peak_frame = s.peak_frame;
  tk.solved.b_basis.peak_weights = s.peak_weights;
  tk.solved.b_basis.labels = s.b.labels;
  sum.seconds_solve += SecondsSince(t0);
  tk.motion = retarget::ModelHeadMotion(s.head_pose, s.head_pose.front().translation(),
                                        Eigen::Matrix3d::Identity());
  tk.gaze = HeadGaze(f.take, s.head_pose);
  FinishTake(c, f.take.rate_hz, s.head_pose, tk);
}

// One take: both techniques, technique B's rig, the head motion, and the files that need
// no rendering (weights CSVs, head pose, glTF of both techniques). A .csv whose header is
// a blendshape capture's is read as one (SolveCaptureTake).
TakeJob PrepareTake(const SetContext& c, const fs::path& path, StimulusSetSummary& sum) {
  const Inputs& in = c.in;
  TakeJob tk;
  tk.stem = path.stem().string();
  const auto named = in.names.find(tk.stem);
  tk.name = named != in.names.end() && !named->second.empty() ? named->second : tk.stem;
  if (HasExtension(path, ".json") ||
      (mocap::MarkerFormatOf(path) == mocap::MarkerFormat::kCsv && capture::IsCaptureFile(path))) {
    SolveCaptureTake(c, path, tk, sum);
    return tk;
  }
  const auto t0 = Clock::now();
  if (in.basis.aus.empty())
    throw InputError(path.string(), 0,
                     "is a marker take, which needs a basis of single-AU recordings (" +
                         OptionField("basis") + "); a folder of blendshape captures needs none");
  solve::TakeFileOptions to;
  to.unfiltered_a = Renders(c.o, Technique::kARaw);
  solve::TakeFileSolution f = solve::SolveTakeFile(in.basis, path, to);
  for (const auto& w : f.warnings) sum.warnings.push_back(path.string() + ": " + w);
  const solve::AlignedTake& take = f.take;
  tk.solved = std::move(f.solved);
  tk.a_raw = std::move(f.a_raw);
  sum.seconds_solve += SecondsSince(t0);
  // Rigid head motion: relative to frame 0, about the face centre of the neutral start.
  Eigen::Vector3d centre_head = Eigen::Vector3d::Zero();
  for (int m = 0; m < take.markers(); ++m)
    centre_head += take.neutral.segment<3>(3 * m) / take.markers();
  tk.motion = retarget::ModelHeadMotion(take.head_to_lab, take.head_to_lab.front() * centre_head);
  // The ground truth's gaze of a built-in take, where it has one for every frame.
  if (const auto g = in.gaze.find(tk.stem); g != in.gaze.end()) {
    if (g->second.cols() == static_cast<Eigen::Index>(tk.motion.size()))
      tk.gaze = g->second;
    else
      sum.warnings.push_back(path.string() + ": the ground truth's gaze has " +
                             std::to_string(g->second.cols()) + " frames for the take's " +
                             std::to_string(tk.motion.size()) + ": not used");
  }
  FinishTake(c, take.rate_hz, take.head_to_lab, tk);
  return tk;
}

// The take's sound (take_sound.h) into `tk`, its warnings into `sum`.
void AttachSound(const fs::path& take, TakeJob& tk, StimulusSetSummary& sum) {
  std::optional<TakeSound> s = ReadTakeSound(take, tk.frames, kMovieFps);
  if (!s) return;
  sum.warnings.insert(sum.warnings.end(), s->warnings.begin(), s->warnings.end());
  tk.sound = std::move(s->sound);
  tk.sound_entry = s->entry;
  ++sum.takes_with_sound;
}

// What every movie shares but what is drawn of the model (which waits for ResolveEyes).
MovieScene SceneOf(const StimulusSetOptions& o, const Inputs& in) {
  MovieScene scene;
  scene.texture = LoadTexture(in.scan);
  scene.renderer.width = kMovieWidth, scene.renderer.height = kMovieHeight;
  scene.renderer.msaa_samples = kMsaaSamples;
  scene.renderer.per_vertex_lighting = !o.per_pixel_lighting;
  scene.video.width = kMovieWidth, scene.video.height = kMovieHeight, scene.video.fps = kMovieFps;
  if (!in.basis.aus.empty())  // a set of captures alone has no marker basis
    scene.rig_a = retarget::RigForAus(in.scan, in.basis.aus, o.model.string());
  scene.neutral = in.scan.neutral.vertices.cast<float>();
  scene.techniques = o.techniques;
  scene.blink_rows_a = retarget::BlinkRows(in.basis.aus);
  scene.seal = retarget::LidSealOf(in.scan);
  scene.frame_per_take = o.framing == Framing::kPerTake;
  scene.every_subframe = o.every_subframe;
  return scene;
}

}  // namespace

Framing ParseFraming(const std::string& name) {
  if (name == "fixed") return Framing::kFixed;
  if (name == "per-take") return Framing::kPerTake;
  throw InputError(OptionField("framing"), 0,
                   "is \"" + name + "\"; it is fixed (one camera for every take) or per-take");
}

fs::path Figure5Picture(const formats::StimulusManifest& m) {
  const formats::ManifestExpression* e = m.Find(formats::Figure5Item(m));
  if (!e) return {};
  const std::string stem =
      e->take.empty() ? AsciiLower(e->name) : fs::path(e->take).stem().string();
  return fs::path("pictures") / ("figure5_" + stem + ".png");
}

std::string StimulusSetSummary::WrittenReport() const {
  const std::string wrote =
      shard.active()
          ? "wrote shard " + std::to_string(shard.index) + " of " + std::to_string(shard.count) +
                " (" + std::to_string(expressions) + " of the takes) to " + out.string()
          : "wrote " + (out / "manifest.json").string();
  return wrote + "\n" + BriefReport();
}

std::string StimulusSetSummary::BriefReport() const {
  char b[512];
  std::snprintf(b, sizeof b,
                "%d %s, %d movies, %d frames in %.1f s (solve %.2f s; summed over %d "
                "render workers: mesh %.2f s, render %.2f s, encode %.2f s)\n"
                "renderer: %s",
                expressions, items.c_str(), movies, frames, seconds_total, seconds_solve,
                render_threads, seconds_mesh, seconds_render, seconds_encode, renderer.c_str());
  std::string out = b;
  if (subframes > pictures_drawn && pictures_drawn > 0) {
    std::snprintf(b, sizeof b,
                  "\nmotion blur: %d pictures drawn for %d sub-frames (as many as each "
                  "frame's motion needs, 2 pixels apart at most)",
                  pictures_drawn, subframes);
    out += b;
  }
  if (takes_with_sound > 0)
    out += "\nsound: " + std::to_string(takes_with_sound) + " of the " + sources +
           " brought theirs (a WAV or movie beside them), in every " + conditions + "'s movie";
  return out;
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
  CheckTechniques(o.techniques);
  StimulusSetSummary sum;
  sum.out = out_dir, sum.shard = o.shard;
  const Inputs in = ReadInputs(o);
  sum.warnings = in.warnings;
  if (o.shard.count > static_cast<int>(in.takes.size()))
    throw InputError(OptionField("shard"), 0,
                     std::to_string(o.shard.count) + " shards of " + o.takes.string() +
                         ", which has " + std::to_string(in.takes.size()) +
                         " takes: at most one shard per take");
  AtomicFolder folder(out_dir, o.shard.active() ? kShardFile : "manifest.json");
  const fs::path root = folder.staging();
  for (const char* sub : {"weights", "pictures", "gltf"}) fs::create_directories(root / sub);

  MovieScene scene = SceneOf(o, in);
  formats::StimulusManifest manifest = ManifestHeader(o, in);

  // Each take solved on this thread (fast); the texture as the PNG file it is, embedded in
  // every glTF.
  const SetContext context{in, scene, o, in.scan.texture_png, root};
  std::vector<TakeJob> jobs;
  std::vector<fs::path> paths;  // of the jobs: every take, or the shard's share
  for (size_t k = 0; k < in.takes.size(); ++k)
    if (InShard(o.shard, k)) {
      paths.push_back(in.takes[k]), jobs.push_back(PrepareTake(context, in.takes[k], sum));
      AttachSound(in.takes[k], jobs.back(), sum);
    }
  // What is drawn, now that the takes say whether they have gaze.
  const EyeGeometry eyes = UseEyes(o, in.scan, jobs, scene, sum);
  manifest.eyes = EyeGeometryName(eyes);
  const model::RenderTopology sub =
      DrawnTopology(in.scan.neutral, eyes, o.subdivision, scene.texture);
  scene.sub = &sub;
  scene.uv = sub.uvs;

  // One worker process per core (at most 4), each drawing and rasterizing on its own
  // thread (movie_jobs.h). No EGL is used in this process before they are forked.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int n_jobs = static_cast<int>(o.techniques.size() * jobs.size());
  sum.render_threads =
      std::max(1, std::min({o.render_threads > 0 ? o.render_threads : cores, n_jobs, 4}));
  Progress progress("stimuli", static_cast<int>(jobs.size()), o.quiet);
  scene.camera =
      RenderMovies(scene, jobs, root, sum.render_threads,
                   [&](size_t k, const std::vector<MovieResult>& results) {
                     for (const MovieResult& m : results) {
                       sum.seconds_mesh += m.seconds_mesh, sum.seconds_render += m.seconds_render,
                           sum.seconds_encode += m.seconds_encode;
                       ++sum.movies;
                       sum.pictures_drawn += m.pictures_drawn, sum.subframes += m.subframes;
                       sum.frames += jobs[k].frames;
                     }
                     manifest.expressions.push_back(ManifestEntry(jobs[k], paths[k], o, results));
                     ++sum.expressions;
                     progress.Step(jobs[k].name);
                   });
  progress.Finish();
  KeepFigure5(manifest, jobs, sum);
  sum.renderer = WriteContactSheet(scene, in.scan, root);  // the workers' camera
  manifest.renderer = sum.renderer;
  for (const auto& e : manifest.expressions)  // rendered all the same, never thrown away
    if (e.touches_border)
      sum.warnings.push_back(
          e.take + ": the face touches the frame border in " + e.name +
          (o.framing == Framing::kPerTake
               ? " although its camera was moved back for its head motion"
               : " (head motion carries it out of the frame at 50 % coverage; --framing "
                 "per-take frames each take on its own)") +
          ": rendered, and face_touches_frame_border recorded in the manifest");
  for (auto& e : manifest.expressions)
    for (const auto& [condition, movie] : e.movies)
      e.sha256[condition] = video::FileSha256Hex(root / movie);
  formats::WriteStimulusManifest(manifest,
                                 root / (o.shard.active() ? kShardManifest : "manifest.json"));
  if (o.shard.active()) {
    std::vector<std::string> takes;
    for (const fs::path& path : in.takes) takes.push_back(fs::relative(path, o.takes).string());
    WriteShardFile(root, o.shard, takes);
  }
  folder.Commit();
  sum.seconds_total = SecondsSince(t_start);
  return sum;
}

}  // namespace facestudy::stimulus_set
