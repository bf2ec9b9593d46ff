#pragma once
// The built-in scan actor's first frame as a stimulus set renders it (the framed camera,
// per-vertex lighting, no MSAA), and what the render tests measure in it: projected
// points, the lids' opening, the pupil. Shared by scan_face_render_test.cpp and
// lid_follow_render_test.cpp.
// FACESTUDY_TEST_PICTURES=DIR writes the frames rendered (grey | green) there as PNGs.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stimuli/actors/scan_actor.h"
#include "stimuli/render/offscreen_renderer.h"
#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::stimulus_set::testing {

using Image = std::vector<uint8_t>;  // 480 x 640 x 3, rows top-down

constexpr int kW = 480, kH = 640;

// The scan actor of seed 1, its texture in the model.
const actors::ScanActor& Scan();

// Frame 0 of a movie of the neutral face, as the stimulus set frames and lights it.
struct Frame {
  Image rgb, rgb_green;  // over the set's grey background, and over pure green
  render::Camera camera;
};

// Renders the neutral (or `positions`, 3 x V) with the faces `keep` (#F flags) drawn, framed as a
// stimulus set frames it or, if given, from `camera`; nullopt without an EGL display. Writes the
// two pictures to $FACESTUDY_TEST_PICTURES/<name>.png when that is set.
std::optional<Frame> RenderNeutral(const std::vector<bool>& keep, const std::string& name,
                                   const render::Camera* camera = nullptr,
                                   const Eigen::Matrix3Xd* positions = nullptr);
// The neutral with the faces `eyes` draws.
std::optional<Frame> RenderNeutral(EyeGeometry eyes);

// Pixel (column, row) of model-frame point p under `cam`, rows top-down.
Eigen::Vector2d Project(const render::Camera& cam, const Eigen::Vector3d& p);

// The neutral's frame for kNone or kStatic (rendered once); null without EGL.
const Frame* FrameOf(EyeGeometry eyes);

// Rec. 601 luma of pixel i.
double Luma(const Image& rgb, size_t i);

// One eye as a frame shows it: the lid opening (pixels where one sees into the head when
// the eye sockets and eyeballs are left out but lids and lashes drawn: the green
// background shows there), the projected front pole of its eyeball (the cornea's apex, its
// frontmost vertex at the neutral: the eye looks along +z, at the camera) and the iris
// radius in pixels.
struct EyeView {
  std::vector<size_t> opening;
  Eigen::Vector2d pole;
  double iris_px = 0;
};

// Both eyes, 0 the one on the viewer's left (the actor's right), seen from `eyes.camera`,
// of the neutral or of `positions` (3 x V: lids and lashes as they are there).
std::array<EyeView, 2> EyeViews(const Frame& eyes, const Eigen::Matrix3Xd* positions = nullptr);

// The centroid (pixels) of the darkest twentieth of `idx` in `rgb`: the pupil.
Eigen::Vector2d PupilCentroid(const Image& rgb, const std::vector<size_t>& idx);

}  // namespace facestudy::stimulus_set::testing
