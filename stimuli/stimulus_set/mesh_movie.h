#pragma once
// One movie of a mesh that moves, as every movie of a stimulus set is drawn: each 30 fps
// frame the average of its sub-frames (the paper's motion blur: 4 at 120 Hz), drawing
// only as many pictures of them as the frame's motion needs. The motion of a frame is the
// largest distance on the screen that a drawn vertex moves from its first sub-frame to
// its last. A frame that moves no more than kStillPx is drawn once, from the mean of its
// sub-frames' meshes; one that moves more is drawn N times, N the fewest (at least 2, at
// most all sub-frames) that keep the pictures kSpacingPx apart at most, picture j from
// the mean of the sub-frames of its Nth of the exposure (each weighted by its share in
// it). With 4 sub-frames: up to 1 pixel 1 picture, up to 4 pixels 2, up to 6 pixels 3,
// beyond that all 4, as every frame was drawn before (`--every-subframe` still draws all).
// bench/motion_blur_bench.sh measures the movies against drawing every sub-frame.
// Internal to the stimulus-set pipeline.

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <memory>

#include "facestudy/audio/audio.h"
#include "stimuli/render/offscreen_renderer.h"
#include "stimuli/stimulus_set/movie_jobs.h"

namespace facestudy::stimulus_set {

inline constexpr double kStillPx = 1.0, kSpacingPx = 2.0;

// The pictures to draw of a frame whose `sub_per_frame` sub-frames move a vertex at most
// `motion_px` on the screen: 1 up to sub_per_frame, as above. `every` draws them all.
int DrawsPerFrame(double motion_px, int sub_per_frame, bool every);

// The largest distance in pixels between the projections of a vertex in `a` and in `b`
// (3 x V each, mm, model frame) through `camera` onto a w x h frame.
double ScreenMotionPx(const Eigen::Matrix3Xf& a, const Eigen::Matrix3Xf& b,
                      const render::Camera& camera, int w, int h);

// One movie of `frames` frames of `sub_per_frame` sub-frames each (motion blur,
// render/motion_blur.h), sub-frame f's mesh mesh_at(f) (3 x V vertices of the scene's
// mesh, mm, model frame) drawn through scene.sub with scene.camera, as many pictures of
// each frame as DrawsPerFrame says (every one with scene.every_subframe); the next picture is drawn
// while one is still being rasterized (Submit / Collect), each frame encoded on a thread
// of its own into `mp4` (H.264, scene.video, with `sound` when not null), and eight
// frames written as the PNG `filmstrip`. Returns the coverage of the first frame, whether
// any frame touches the border, the pictures drawn of the sub-frames there were, and the
// stage times (mesh_at's in seconds_mesh).
MovieResult RenderMeshMovie(const MovieScene& scene, render::OffscreenRenderer& renderer,
                            int frames, int sub_per_frame,
                            const std::function<Eigen::Matrix3Xf(int)>& mesh_at,
                            std::shared_ptr<const audio::Audio> sound,
                            const std::filesystem::path& mp4,
                            const std::filesystem::path& filmstrip);

}  // namespace facestudy::stimulus_set
