#pragma once
// Lids that follow the eyes: the face model's look shapes (ICT-FaceKit's
// eyeLook{Down,In,Out,Up}_{L,R}, model/mesh.h) weighted by the gaze the eyes have in the
// head, so that the upper lid rides down on a downward gaze and up on an upward one, and
// the lid corners follow a sideways look. The eyeballs themselves turn rigidly
// (eye_gaze.h); the look shapes' deltas on eyeball vertices are left out.
//
// Frames and signs are eye_gaze.h's: gaze is 4 angles (radians) in the head, left eye yaw,
// left eye pitch, right eye yaw, right eye pitch, "left" the actor's own (+x); yaw > 0
// toward +x, which is outward for the left eye and inward for the right; pitch > 0 up.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "stimuli/model/mesh.h"
#include "stimuli/retarget/eye_gaze.h"

namespace facestudy::retarget {

// The look (degrees) at which a look shape has weight 1: weight = |angle| / kLookShapeDeg,
// at most 1. The upper lid's margin over the pupil of the built-in head keeps its height
// in the frame as the eye looks down with this scale (docs/stimuli.md, tested in
// lid_follow_render_test.cpp). ARKit's eyeLook weights are read as gaze with the same
// scale (capture::CaptureOptions::look_weight_deg's default).
inline constexpr double kLookShapeDeg = 30;

// The directions of the look shapes, in their label order.
enum LookDirection { kLookDown = 0, kLookIn = 1, kLookOut = 2, kLookUp = 3 };

struct LidRig {
  // [eye][direction]: eye 0 the actor's left (_L), 1 the right; the vertices a look
  // shape moves (not the eyeballs') and their deltas, 3 x N mm.
  std::array<std::array<std::vector<int>, 4>, 2> vertices;
  std::array<std::array<Eigen::Matrix3Xf, 4>, 2> deltas;
  // The model has at least one look shape.
  bool valid() const;
};

// The lid rig of `model`'s look shapes, without the vertices of `eyes` (its eyeballs).
// Not valid for a model without look shapes.
LidRig LidRigOf(const model::BlendshapeModel& model, const EyeRig& eyes);

// The weights, [eye][direction] in 0..1, of a gaze (4, radians) for eyes closed by
// `closure` (2, per eye: the blink's weight, 0 open to 1 shut): the look's weight times
// (1 - closure), so that a blink closes the lid where the blink shape puts it.
std::array<std::array<float, 4>, 2> LookWeights(const Eigen::Vector4d& gaze,
                                                const Eigen::Vector2d& closure);

// Per eye (the actor's left, right): the row of its blink in weights on the AU labels
// `aus` (K): AU45L / AU45R where the basis has them, else AU45; -1 without.
std::array<int, 2> BlinkRows(const std::vector<std::string>& aus);

// Adds the look shapes of `gaze` to `mesh` (3 x V, model frame, the rig's vertex order).
void FollowLids(const LidRig& rig, const Eigen::Vector4d& gaze, const Eigen::Vector2d& closure,
                Eigen::Matrix3Xf& mesh);

}  // namespace facestudy::retarget
