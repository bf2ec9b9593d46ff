#pragma once
// The stimulus-set pipeline (the paper's sections 2.4 and 3.1): every complex expression
// is decomposed with techniques A and B (and A-raw when asked, technique.h), retargeted
// onto the scan model with the recorded
// head motion, rendered offscreen with motion blur (each 30 Hz frame averages its four
// 120 Hz sub-frames), encoded as H.264 MP4 and measured. Writes into one folder:
//   manifest.json                    expressions, movies, fps, duration, head speed, mesh
//                                    difference, residuals (facestudy/formats)
//   <stem>_A.mp4, <stem>_B.mp4       480 x 640, 30 fps, yuv420p, faststart (one movie per
//                                    technique: <stem>_A-raw.mp4 too with A-raw)
//   weights/<stem>_A.csv, _B.csv     the weights; the head pose per frame (*_head_pose.csv)
//   gltf/<stem>_A.glb, _B.glb        mesh, morph targets, weight and head animation
//   pictures/contact_sheet.png       the scan actor's neutral face and every AU at its peak
//   pictures/<stem>_A_filmstrip.png  eight frames of each movie
//   pictures/figure5_<stem>.png      the weights of Figure 5's item (Figure5Picture;
//                                    drawn by `facestudy stimuli`)
// The parts: movie_jobs (the render workers), pictures (contact sheets, textures).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "facestudy/formats/stimulus_manifest.h"
#include "stimuli/model/obj.h"
#include "stimuli/model/render_topology.h"
#include "stimuli/render/offscreen_renderer.h"
#include "stimuli/solve/decompose.h"
#include "stimuli/stimulus_set/shards.h"
#include "stimuli/stimulus_set/technique.h"

namespace facestudy::stimulus_set {

// Which eye geometry is drawn: none (the paper: its scans had no eyeballs; the groups
// named eyeball* and eyelashes* are left out), the model's eyeballs and lashes looking
// at the camera (static), with the lids closing over them, or the eyeballs rotating with
// each take's gaze (tracked: a capture's, or a built-in take's from the ground truth; a
// take without gaze looks at the camera). Auto is tracked when the model has eyeballs of
// both sides (retarget/eye_gaze.h) and a capture take has gaze, else none (so the paper's
// set, of the built-in takes, keeps none).
enum class EyeGeometry { kNone, kStatic, kTracked, kAuto };

// How the takes are framed: one camera for every take, framed on the neutral face at 50 %
// of the frame (fixed, the paper's: a take whose head motion carries the face to a border
// is rendered so, warned about and recorded), or each take's own camera, moved back from
// that one as far as its head motion needs for the face to stay inside the frame over
// all its frames (per-take: its face scale is recorded in the manifest's covariates as
// framing_scale, 1 for a take that needs no more room).
enum class Framing { kFixed, kPerTake };

// "fixed" or "per-take" into a Framing; throws InputError(OptionField("framing"), 0, ...)
// for any other word.
Framing ParseFraming(const std::string& name);

// "none", "static", "tracked" ("auto" for kAuto).
const char* EyeGeometryName(EyeGeometry eyes);

// The eye geometry called `name` (EyeGeometryName's words: "none", "static", "tracked",
// "auto"; exact, lower case). Throws InputError(OptionField("eyes"), 0, ...) for any other word.
EyeGeometry ParseEyeGeometry(const std::string& name);

// What every movie of a set is: 480 x 640 pixels at 30 frames per second, drawn without
// multisampling (the motion blur already averages 4 sub-frames; 4 samples cost 3x on
// llvmpipe).
inline constexpr int kMovieFps = 30, kMovieWidth = 480, kMovieHeight = 640, kMsaaSamples = 0;

// Meshes with fewer vertices than this are subdivided once by default (Loop); denser
// ones (the built-in ICT head: 25,959) are drawn as they are.
inline constexpr int kSubdivideBelowVertices = 10000;

struct StimulusSetOptions {
  // Folder of single-AU recordings, the basis of marker takes; empty for a folder of
  // blendshape captures, which drive the face's own shapes (capture::FaceShapeLabels).
  std::filesystem::path basis;
  std::filesystem::path takes;                             // folder of complex-expression takes
  std::filesystem::path model;                             // scan OBJ folder
  model::LengthUnit model_units = model::LengthUnit::kMm;  // of the OBJ folder
  std::filesystem::path ground_truth;  // optional: ground_truth.json for names and gaze
  // Empty: the common basis of model and mocap (marker takes) and every face shape a
  // capture has (captures); else those AUs only.
  std::vector<std::string> aus;
  EyeGeometry eyes = EyeGeometry::kAuto;
  Framing framing = Framing::kFixed;
  // The techniques rendered, the set's conditions in this order (CheckTechniques: A
  // required, two or more, none twice); {A, B} is the paper's set.
  std::vector<Technique> techniques = {Technique::kA, Technique::kB};
  int subdivision = -1;  // Loop steps: 0 or 1; -1: 1 below kSubdivideBelowVertices, else 0
  // Blinn shading evaluated per pixel instead of per vertex. Per vertex is what OpenGL's
  // fixed pipeline of the paper's time did; on the subdivided face (triangles of about
  // 2 pixels) it is 61 dB from per pixel and 1.2x faster on llvmpipe (bench/render_bench).
  bool per_pixel_lighting = false;
  // Every sub-frame of the motion blur drawn (as sets were before; mesh_movie.h), instead
  // of one or two pictures of a frame whose vertices move at most 1 or 2 pixels in it.
  bool every_subframe = false;
  // Movies rendered at once, each in a worker process of its own; 0: one per core (at most
  // 4).
  int render_threads = 0;
  bool quiet = false;
  // A share of the takes only, written as a shard folder for MergeShards (shards.h).
  ShardSpec shard;
};

struct StimulusSetSummary {
  int expressions = 0, movies = 0, frames = 0;
  int pictures_drawn = 0, subframes = 0;  // of the motion blur's sub-frames (mesh_movie.h)
  // What the report calls the items, what brings a sound and a condition: "expressions",
  // "takes" and "technique" for takes; "utterances", "utterances" and "method" for vertex
  // sequences (sequence_set.h).
  std::string items = "expressions", sources = "takes", conditions = "technique";
  int takes_with_sound = 0;  // takes that brought their sound (take_sound.h)
  std::string renderer;
  int render_threads = 1;
  // Stage times; mesh, render and encode are summed over the render workers.
  double seconds_solve = 0, seconds_mesh = 0, seconds_render = 0, seconds_encode = 0,
         seconds_total = 0;
  // Figure 5's item of the set (formats::Figure5Item its manifest; of a shard, of its
  // share), its decompositions (K x F at plot_rate_hz, Hz) and the picture to draw them in
  // (Figure5Picture, relative to the set). Empty and 0 when no item has both weights.
  std::string plot_item;
  solve::Decomposition plot_a, plot_b;
  double plot_rate_hz = 0;
  std::filesystem::path plot_picture;
  // Where the set was written (as given) and the share it holds.
  std::filesystem::path out;
  ShardSpec shard;
  // What the caller should tell the user about the inputs (a take that reads oddly, say):
  // library code returns its warnings and never writes them itself.
  std::vector<std::string> warnings;
  // "N expressions, M movies, F frames in T s (solve ...)\nrenderer: ...", and with sound
  // "\nsound: K of the takes brought theirs (a WAV or movie beside them), in every
  // technique's movie" (`items`, `sources` and `conditions` for the words).
  std::string BriefReport() const;
  // What `facestudy stimuli` tells the user: "wrote OUT/manifest.json", or for a shard
  // "wrote shard K of N (n of the takes) to OUT", then a line break and BriefReport().
  std::string WrittenReport() const;
};

// Builds the set into `out` (replacing an earlier one; nothing half-written is left), or
// with options.shard its share as a shard folder (shards.h). Throws InputError for an AU
// the scan model lacks, meshes of differing topology, an output folder that cannot be
// written, a list of techniques CheckTechniques refuses, more shards than takes, or no EGL
// display.
StimulusSetSummary BuildStimulusSet(const StimulusSetOptions& options,
                                    const std::filesystem::path& out);

// The camera of every stimulus movie (model frame, mm): 16 degrees vertical field of view
// on the face centre; bench/render_bench draws with the same.
render::Camera StimulusCamera();

// The picture of Figure 5's item (formats::Figure5Item) of the set whose manifest is `m`,
// relative to the set: pictures/figure5_<stem>.png, the stem that of the item's take, as
// its movies are named (happy.c3d: pictures/figure5_happy.png; an item without a take:
// its name in ASCII lower case). Empty when no item has weights of both A and B.
std::filesystem::path Figure5Picture(const formats::StimulusManifest& m);

// The options for a folder written by `facestudy actors`.
StimulusSetOptions ActorsStimulusOptions(const std::filesystem::path& actors);

}  // namespace facestudy::stimulus_set
