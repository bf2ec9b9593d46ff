#include "stimuli/stimulus_set/sequence_set.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "facestudy/common/ascii.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "facestudy/common/progress.h"
#include "facestudy/common/stopwatch.h"
#include "facestudy/common/version.h"
#include "media/file_digest.h"
#include "stimuli/capture/vertex_sequence.h"
#include "stimuli/metrics/talking_head_metrics.h"
#include "stimuli/model/ply.h"
#include "stimuli/stimulus_set/contact_sheet.h"
#include "stimuli/stimulus_set/drawn_face.h"
#include "stimuli/stimulus_set/mesh_movie.h"
#include "stimuli/stimulus_set/movie_jobs.h"
#include "stimuli/stimulus_set/render_workers.h"
#include "stimuli/stimulus_set/take_sound.h"

namespace facestudy::stimulus_set {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kSubFrames = 4;  // per movie frame, as a 120 Hz take at 30 fps

// The method folders of `dir` (its sub-folders holding a .npy), by name, or `wanted`
// in its order (each must be one).
std::vector<std::string> Methods(const fs::path& dir, const std::vector<std::string>& wanted) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), 0, "is not a folder");
  std::set<std::string> found;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(e.path()))
      if (f.is_regular_file() && HasExtension(f.path(), ".npy")) {
        found.insert(e.path().filename().string());
        break;
      }
  }
  if (found.empty())
    throw InputError(dir.string(), 0,
                     "has no method folder: put each method's .npy sequences in a folder of "
                     "its own (faceformer/sentence01.npy, codetalker/sentence01.npy)");
  if (wanted.empty()) return {found.begin(), found.end()};
  for (const std::string& c : wanted)
    if (!found.count(c))
      throw InputError(OptionField("conditions"), 0,
                       c + " is not a method folder of " + dir.string() + " holding .npy files");
  return wanted;
}

// The utterances (.npy stems) of every method; each method must have the same.
std::vector<std::string> Utterances(const fs::path& dir, const std::vector<std::string>& methods) {
  std::map<std::string, std::set<std::string>> of;
  for (const std::string& m : methods)
    for (const auto& f : fs::directory_iterator(dir / m))
      if (f.is_regular_file() && HasExtension(f.path(), ".npy"))
        of[m].insert(f.path().stem().string());
  const std::set<std::string>& first = of[methods.front()];
  for (const std::string& m : methods)
    for (const auto& [a, b] : {std::pair(m, methods.front()), std::pair(methods.front(), m)})
      for (const std::string& u : of[b])
        if (!of[a].count(u))
          throw InputError((dir / a).string(), 0,
                           "has no " + u + ".npy, which " + b +
                               " has: every method needs a sequence of every utterance");
  return {first.begin(), first.end()};
}

// Movie frames of a sequence of `t` frames at `fps`: round(t / fps x 30), at least 1.
int MovieFrames(int t, double fps) {
  return std::max(1, static_cast<int>(std::lround(t / fps * kMovieFps)));
}

// 3 x V at sub-frame `f` ((4n + k) / 120 s): the linear interpolation of the frames about it.
Eigen::Matrix3Xf FrameAt(const capture::VertexSequence& s, int f) {
  const double p = f / static_cast<double>(kMovieFps * kSubFrames) * s.fps;
  const int last = s.frame_count() - 1;
  const int i = std::min(static_cast<int>(std::floor(p)), last);
  const double u = i >= last ? 0.0 : p - i;
  const size_t a = static_cast<size_t>(i), b = static_cast<size_t>(std::min(i + 1, last));
  return ((1.0 - u) * s.frames[a] + u * s.frames[b]).cast<float>();
}

// What the set knows of one movie before rendering it.
struct SequenceMovie {
  std::string utterance, method;
  fs::path npy;
  int frames = 0;  // movie frames, the item's shortest
  std::shared_ptr<const audio::Audio> sound;
  formats::ManifestAudio sound_entry;
};

// Everything read before the workers start: the template, the movies, their metrics.
struct SequenceInputs {
  model::TriangleMesh templ;
  std::vector<std::string> methods, utterances;
  std::vector<SequenceMovie> movies;  // utterance-major, methods in order
  // utterance -> covariate -> method -> value
  std::map<std::string, std::map<std::string, std::map<std::string, double>>> metrics;
  std::vector<std::string> warnings;
};

capture::VertexSequence Read(const SequenceSetOptions& o, const SequenceInputs& in,
                             const fs::path& npy) {
  return capture::ReadVertexSequence(npy, in.templ, o.template_mesh.string(), o.fps, o.unit);
}

// The metrics of every method's sequence of `utterance` against the truth's.
void Measure(const SequenceSetOptions& o, const std::vector<int>& lip,
             const std::vector<int>& upper, const std::vector<capture::VertexSequence>& seqs,
             const std::string& utterance, SequenceInputs& in) {
  const auto truth = std::find(in.methods.begin(), in.methods.end(), o.truth);
  const capture::VertexSequence& t = seqs[static_cast<size_t>(truth - in.methods.begin())];
  const Eigen::Matrix3Xd neutral = in.templ.vertices;
  auto& m = in.metrics[utterance];
  for (size_t k = 0; k < seqs.size(); ++k) {
    const std::string& method = in.methods[k];
    m["lip_vertex_error_mm"][method] =
        metrics::LipVertexError(seqs[k].frames, t.frames, lip, metrics::Distance::kEuclidean);
    m["lip_vertex_error_mm2"][method] =
        metrics::LipVertexError(seqs[k].frames, t.frames, lip, metrics::Distance::kSquared);
    if (upper.empty()) continue;
    m["upper_face_dynamics_deviation_mm2"][method] = metrics::UpperFaceDynamicsDeviation(
        seqs[k].frames, t.frames, neutral, upper, metrics::Distance::kSquared);
    m["upper_face_dynamics_deviation_mm"][method] = metrics::UpperFaceDynamicsDeviation(
        seqs[k].frames, t.frames, neutral, upper, metrics::Distance::kEuclidean);
  }
}

// The utterance's sound for `method`: its own WAV (or movie), else the folder's.
void FindSound(const SequenceSetOptions& o, SequenceMovie& mv, SequenceInputs& in) {
  std::optional<TakeSound> s = ReadTakeSound(mv.npy, mv.frames, kMovieFps);
  if (!s) s = ReadTakeSound(o.sequences / (mv.utterance + ".npy"), mv.frames, kMovieFps);
  if (!s) return;
  for (const std::string& w : s->warnings)
    if (std::find(in.warnings.begin(), in.warnings.end(), w) == in.warnings.end())
      in.warnings.push_back(w);
  mv.sound = std::move(s->sound);
  mv.sound_entry = s->entry;
}

// Reads and checks everything, one utterance's sequences at a time (a sequence of
// VOCASET's 5,023 vertices is 0.1 MB a frame): each is read again by the worker that
// renders it.
SequenceInputs ReadSequenceInputs(const SequenceSetOptions& o) {
  if (!(o.fps > 0) || !std::isfinite(o.fps))
    throw InputError(OptionField("fps"), 0, "must be a number of frames per second above 0");
  SequenceInputs in;
  in.methods = Methods(o.sequences, o.conditions);
  in.utterances = Utterances(o.sequences, in.methods);
  in.templ = model::ReadTemplateMesh(o.template_mesh, o.unit);
  const bool measured = !o.truth.empty();
  if (measured && std::find(in.methods.begin(), in.methods.end(), o.truth) == in.methods.end())
    throw InputError(OptionField("truth"), 0,
                     o.truth + " is not a method folder of " + o.sequences.string());
  if (!o.lip_vertices.empty() && !measured)
    throw InputError(OptionField("lip-vertices"), 0,
                     "needs " + OptionField("truth") + ", the method folder of the ground truth");
  if (measured && o.lip_vertices.empty())
    throw InputError(OptionField("truth"), 0,
                     "needs " + OptionField("lip-vertices") + ", the lab's list of lip vertices");
  const int v = in.templ.vertex_count();
  const std::vector<int> lip =
      measured ? metrics::ReadVertexIndexList(o.lip_vertices, v) : std::vector<int>();
  const std::vector<int> upper = measured && !o.upper_vertices.empty()
                                     ? metrics::ReadVertexIndexList(o.upper_vertices, v)
                                     : std::vector<int>();
  for (const std::string& u : in.utterances) {
    std::vector<capture::VertexSequence> seqs;
    int shortest = INT32_MAX, longest = 0;
    for (const std::string& m : in.methods) {
      seqs.push_back(Read(o, in, o.sequences / m / (u + ".npy")));
      for (const std::string& w : seqs.back().warnings) in.warnings.push_back(w);
      shortest = std::min(shortest, MovieFrames(seqs.back().frame_count(), o.fps));
      longest = std::max(longest, MovieFrames(seqs.back().frame_count(), o.fps));
    }
    if (longest != shortest)
      in.warnings.push_back(u + ": the methods' sequences make movies of " +
                            std::to_string(shortest) + " to " + std::to_string(longest) +
                            " frames: every movie of " + u + " is cut to " +
                            std::to_string(shortest) + ", so the clips of a trial end together");
    if (measured) Measure(o, lip, upper, seqs, u, in);
    for (size_t k = 0; k < in.methods.size(); ++k) {
      SequenceMovie mv;
      mv.utterance = u, mv.method = in.methods[k], mv.frames = shortest;
      mv.npy = o.sequences / in.methods[k] / (u + ".npy");
      FindSound(o, mv, in);
      in.movies.push_back(std::move(mv));
    }
  }
  return in;
}

// The manifest entry of utterance `u`, whose movies are in.movies[first ..] with `results`.
formats::ManifestExpression Entry(const SequenceInputs& in, size_t first,
                                  const std::vector<MovieResult>& results, const fs::path& root) {
  formats::ManifestExpression e;
  const SequenceMovie& head = in.movies[first];
  e.name = head.utterance;
  e.frames = head.frames;
  e.duration_s = head.frames / static_cast<double>(kMovieFps);
  for (size_t k = 0; k < in.methods.size(); ++k) {
    const SequenceMovie& mv = in.movies[first + k];
    const std::string movie = mv.utterance + "_" + mv.method + ".mp4";
    e.movies[mv.method] = movie;
    e.sha256[mv.method] = video::FileSha256Hex(root / movie);
    if (mv.sound) e.audio[mv.method] = mv.sound_entry;
    e.face_coverage_start[mv.method] = results[first + k].coverage;
    e.touches_border |= results[first + k].touches_border;
  }
  if (const auto m = in.metrics.find(e.name); m != in.metrics.end())
    e.condition_covariates = m->second;
  return e;
}

}  // namespace

StimulusSetSummary BuildSequenceSet(const SequenceSetOptions& o, const fs::path& out_dir) {
  const auto t_start = Clock::now();
  StimulusSetSummary sum;
  sum.out = out_dir;
  const SequenceInputs in = ReadSequenceInputs(o);
  sum.warnings = in.warnings;
  sum.seconds_solve = SecondsSince(t_start);  // reading and measuring
  AtomicFolder folder(out_dir, "manifest.json");
  const fs::path root = folder.staging();
  fs::create_directories(root / "pictures");

  MovieScene scene;
  scene.texture = Texture{{200, 160, 140, 255}, 1, 1};  // skin, as a model without texture
  scene.renderer.width = kMovieWidth, scene.renderer.height = kMovieHeight;
  scene.renderer.msaa_samples = kMsaaSamples;
  scene.renderer.per_vertex_lighting = !o.per_pixel_lighting;
  scene.video.width = kMovieWidth, scene.video.height = kMovieHeight, scene.video.fps = kMovieFps;
  scene.neutral = in.templ.vertices.cast<float>();
  const model::RenderTopology sub =
      DrawnTopology(in.templ, EyeGeometry::kStatic, o.subdivision, scene.texture);
  scene.sub = &sub;
  scene.uv = sub.uvs;

  const int n_jobs = static_cast<int>(in.movies.size());
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  sum.render_threads =
      std::max(1, std::min({o.render_threads > 0 ? o.render_threads : cores, n_jobs, 4}));
  std::vector<MovieResult> results(in.movies.size());
  MovieScene framed = scene;
  Progress progress("stimuli", n_jobs, o.quiet);
  auto start = [&](render::OffscreenRenderer& r) {
    framed.camera = FrameFace(scene, scene.neutral, kFaceCoverage, r);
    r.SetMesh(sub.faces, scene.uv, scene.texture.rgba, 1, 1);
    return framed.camera;
  };
  auto job = [&](render::OffscreenRenderer& r, int k) {
    const SequenceMovie& mv = in.movies[static_cast<size_t>(k)];
    const capture::VertexSequence s = Read(o, in, mv.npy);
    const std::string stem = mv.utterance + "_" + mv.method;
    return RenderMeshMovie(
        framed, r, mv.frames, kSubFrames, [&](int f) { return FrameAt(s, f); }, mv.sound,
        root / (stem + ".mp4"), root / "pictures" / (stem + "_filmstrip.png"));
  };
  auto done = [&](int k, const MovieResult& r) {
    results[static_cast<size_t>(k)] = r;
    sum.seconds_mesh += r.seconds_mesh, sum.seconds_render += r.seconds_render;
    sum.seconds_encode += r.seconds_encode;
    const SequenceMovie& mv = in.movies[static_cast<size_t>(k)];
    sum.frames += mv.frames, ++sum.movies;
    sum.pictures_drawn += r.pictures_drawn, sum.subframes += r.subframes;
    progress.Step(mv.utterance + " " + mv.method);
  };
  scene.camera = RunRenderWorkers(scene.renderer, n_jobs, sum.render_threads, start, job, done);
  progress.Finish();

  formats::StimulusManifest manifest;
  manifest.generator = std::string("facestudy stimuli sequences ") + kVersion;
  manifest.conditions = in.methods;
  manifest.fps = kMovieFps, manifest.width = kMovieWidth, manifest.height = kMovieHeight;
  manifest.lighting = o.per_pixel_lighting ? "Blinn per pixel" : "Blinn per vertex";
  manifest.motion_blur_subframes = kSubFrames;
  manifest.eyes = "as the sequences move them";
  const size_t per = in.methods.size();
  for (size_t u = 0; u < in.utterances.size(); ++u) {
    manifest.expressions.push_back(Entry(in, u * per, results, root));
    sum.takes_with_sound += in.movies[u * per].sound ? 1 : 0;
    if (manifest.expressions.back().touches_border)
      sum.warnings.push_back(in.utterances[u] +
                             ": the face touches the frame border: rendered, and "
                             "face_touches_frame_border recorded in the manifest");
  }
  sum.expressions = static_cast<int>(in.utterances.size());
  sum.items = sum.sources = "utterances", sum.conditions = "method";
  model::BlendshapeModel templ;  // the template alone, framed as every movie
  templ.neutral = in.templ;
  sum.renderer = WriteContactSheet(scene, templ, root);
  manifest.renderer = sum.renderer;
  formats::WriteStimulusManifest(manifest, root / "manifest.json");
  folder.Commit();
  sum.seconds_total = SecondsSince(t_start);
  return sum;
}

}  // namespace facestudy::stimulus_set
