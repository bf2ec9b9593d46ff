#pragma once
// A closed blink that is closed. At its full weight the built-in head's blink shape
// (ICT-FaceKit's eyeBlink, AU45) leaves the upper lid's margin a millimetre short of the
// lower one, so the eye socket shows between the lids as a dark line, and it lays the
// lashes flat over the lower lid as a dark band. Sealing the lids, per eye, as it closes:
//   - the lid is carried a further kSealOvershoot of the blink shape's deltas, ramped in
//     by a smoothstep over closure kSealFrom..1, so the margins meet at full closure and
//     nothing changes below kSealFrom;
//   - the upper lashes (the lash vertices the blink moves at least half as far as the
//     lash it moves most; the lower lashes stay) fold onto the lid margin they grow from,
//     each lash vertex moving toward its root, the nearest vertex of the lid the blink
//     moves most, by the closure's fraction of the way (the blink shape swings them
//     18 mm, more than twice the lid's travel, which a linear shape cannot turn).
// Frames: the model frame (mm), before the head motion; eyes as lid_follow.h ("left" the
// actor's own, +x).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "stimuli/model/mesh.h"

namespace facestudy::retarget {

inline constexpr double kSealOvershoot = 0.3, kSealFrom = 0.6;

struct LidSeal {
  // [eye]: the vertices the eye's blink moves (not lashes) and their deltas (3 x N, mm, at
  // weight 1), and the lash vertices with their roots (vertex indices of the lid).
  std::array<std::vector<int>, 2> lid;
  std::array<Eigen::Matrix3Xf, 2> lid_delta;
  std::array<std::vector<int>, 2> lash, root;
  bool valid() const { return !lid[0].empty() || !lid[1].empty(); }
};

// The seal of `model`: its blink per eye from AU45L and AU45R where it has them, else
// AU45 split at x = 0; lashes are the vertices of the parts named eyelashes*. Not valid
// for a model without a blink shape.
LidSeal LidSealOf(const model::BlendshapeModel& model);

// The ramp of the seal at `closure` (0 open .. 1 shut): smoothstep from kSealFrom to 1.
double SealRamp(double closure);

// Seals `mesh` (3 x V, model frame, the model's vertex order, posed with the blink at
// `closure` per eye: 2, 0..1) as described above. Nothing for a closure at or below
// kSealFrom but the lashes' fold.
void SealLids(const LidSeal& seal, const Eigen::Vector2d& closure, Eigen::Matrix3Xf& mesh);

}  // namespace facestudy::retarget
