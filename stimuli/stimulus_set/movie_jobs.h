#pragma once
// The movies of a stimulus set: one per take and technique (A, B, A-raw), rendered offscreen with
// motion blur and encoded in worker processes, each with its own EGL display and context.
// Processes, not threads: the contexts of one process share one llvmpipe rasterizer, and
// two processes each rasterizing on its drawing thread (LP_NUM_THREADS=0) finish the same
// movies sooner than two contexts of one process on 2 cores (README, "Speed").
// Internal to the stimulus-set pipeline; output does not depend on which worker renders a
// movie.

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "facestudy/audio/audio.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "media/h264_writer.h"
#include "stimuli/model/render_topology.h"
#include "stimuli/render/offscreen_renderer.h"
#include "stimuli/retarget/eye_gaze.h"
#include "stimuli/retarget/lid_follow.h"
#include "stimuli/retarget/lid_seal.h"
#include "stimuli/retarget/retarget.h"
#include "stimuli/solve/solve_take.h"
#include "stimuli/stimulus_set/pictures.h"
#include "stimuli/stimulus_set/render_workers.h"
#include "stimuli/stimulus_set/technique.h"

namespace facestudy::stimulus_set {

// What every movie of a set shares.
struct MovieScene {
  const model::RenderTopology* sub = nullptr;  // what is drawn of the scan mesh (V -> V')
  Eigen::Matrix2Xf uv;                         // 2 x V' UVs of the drawn mesh
  Texture texture;
  render::Camera camera;     // model frame, mm; what RenderMovies returns
  Eigen::Matrix3Xf neutral;  // 3 x V, mm, model frame: the scan's neutral, which is framed
  render::RendererOptions renderer;
  video::H264Options video;
  retarget::Rig rig_a;  // technique A on the scan model (A-raw poses it too)
  std::vector<Technique> techniques = {Technique::kA, Technique::kB};  // a movie each, in order
  retarget::EyeRig eye_rig;  // valid: the eyes follow each take's gaze (EyeGeometry::kTracked)
  // With the eye rig: the lids follow the gaze by the model's look shapes (none: they stay).
  retarget::LidRig lids;
  // The lids sealed at a full blink (retarget/lid_seal.h); not valid: left as posed.
  retarget::LidSeal seal;
  // Framing::kPerTake: each take's camera is FrameTake's, else every take has `camera`.
  bool frame_per_take = false;
  // Every sub-frame drawn, however little a frame moves (mesh_movie.h: else as many as
  // its motion needs).
  bool every_subframe = false;
  // Per eye (the actor's left, right): the row of its blink (AU45, or AU45L / AU45R) in
  // technique A's weights, -1 without one; a blink lets the lids' look shapes go
  // (retarget::LookWeights). Technique B's blink is its second weight.
  std::array<int, 2> blink_rows_a{-1, -1};
};

// One take, solved, with what its movies need.
struct TakeJob {
  std::string stem, name;  // file stem ("happy"), expression name ("Happy")
  solve::TakeSolution solved;
  solve::Decomposition a_raw;             // K x F: technique A without the marker low-pass; empty
                                          // unless A-raw is rendered
  retarget::Rig rig_b;                    // technique B on the scan model
  std::vector<Eigen::Isometry3d> motion;  // F sub-frames: model-frame head motion since 0
  int frames = 0, sub_per_frame = 1;      // movie frames, sub-frames averaged per frame
  double rate_hz = 0;                     // the take's frames (sub-frames) per second, Hz
  double head_speed_mm_s = 0;             // metrics::HeadSpeedMmPerS of `motion`
  std::string capture_format, capture_mapping;  // a blendshape capture's; empty for markers
  // 4 x F sub-frames: the eyes' gaze in the head (retarget/eye_gaze.h, radians); empty
  // when the take has none (the eyes look at the camera).
  Eigen::Matrix4Xd gaze;
  // Technique A's shapes where the take has its own (a capture's: the face's shapes it
  // drives, capture::FaceShapeLabels): their labels, rig and blink rows (as
  // MovieScene's); aus_a empty: the scene's, the marker basis's.
  std::vector<std::string> aus_a;
  retarget::Rig rig_a;
  std::array<int, 2> blink_rows_a{-1, -1};
  // The take's sound (take_sound.h), fitted to its `frames` movie frames, and what the
  // manifest records of it; null when the take brings none.
  std::shared_ptr<const audio::Audio> sound;
  formats::ManifestAudio sound_entry;

  // The weights technique `t` animates: solved.a, solved.b or a_raw.
  const solve::Decomposition& Weights(Technique t) const;
  // Technique A's rig and blink rows for this take: its own, or the scene's.
  const retarget::Rig& RigA(const MovieScene& scene) const {
    return aus_a.empty() ? scene.rig_a : rig_a;
  }
  const std::array<int, 2>& BlinkRowsA(const MovieScene& scene) const {
    return aus_a.empty() ? scene.blink_rows_a : blink_rows_a;
  }
};

// Pixels kept free at each border of a take framed on its own (FrameTake).
inline constexpr int kFramingMarginPx = 4;

// The camera of take `tk` framed on its own: scene.camera moved back along its axis until
// the face of technique A's movie (every fourth movie frame and the last, drawn with
// `renderer`, whose mesh is the scene's) stays kFramingMarginPx inside every border, in at
// most 4 rounds; scene.camera itself when it does already. *scale: the face's size
// against scene.camera's (1, or below 1 for a take framed farther).
render::Camera FrameTake(const MovieScene& scene, const TakeJob& tk,
                         render::OffscreenRenderer& renderer, double* scale);

// Renders movie <stem>_<technique>.mp4 (technique: TechniqueName of each of
// scene.techniques) and its filmstrip for every take into
// `root`, in `workers` forked processes; each first frames scene.neutral
// (FrameFace(scene, neutral, kFaceCoverage, its renderer), the same camera in every worker) and
// returns it (framed in this process when there are no takes). `done(k, results)` is called in
// the calling process for take k, in take order, as soon as all its movies are written, with one
// result per technique in the order of scene.techniques. The first
// failure of any worker (InputError kept as such) is rethrown once all have stopped; a worker that
// dies is a runtime_error. The calling process must have one thread and must never have used EGL (a
// fork copies no driver threads and no other thread's locks): RenderMovies checks both and throws
// std::logic_error otherwise, before anything is forked.
render::Camera RenderMovies(
    const MovieScene& scene, const std::vector<TakeJob>& takes, const std::filesystem::path& root,
    int workers, const std::function<void(size_t, const std::vector<MovieResult>&)>& done);

}  // namespace facestudy::stimulus_set
