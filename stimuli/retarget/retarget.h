#pragma once
// Retargeting (the paper's section 2.4): AU weights drive the scan model by label (the
// semantic correspondence), and the recorded rigid head motion is carried over from the
// mocap head frame to the model frame, relative to the first frame so that every
// expression starts identically.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "stimuli/model/mesh.h"

namespace facestudy::retarget {

// Rotation from the capture lab frame to the model frame. The default is the usual
// optical-capture convention (z up, the actor facing -y): model x = lab x, model y =
// lab z, model z = -lab y.
Eigen::Matrix3d DefaultLabToModel();

// Per frame, the rigid motion of the head in the model frame since frame 0 (x_model(f) =
// M_f * x_model(0)), from the per-frame head poses (reference head frame -> lab) and
// the lab position (mm) of the point that maps to the model origin (the face centre).
std::vector<Eigen::Isometry3d> ModelHeadMotion(
    const std::vector<Eigen::Isometry3d>& head_to_lab, const Eigen::Vector3d& face_centre_lab,
    const Eigen::Matrix3d& lab_to_model = DefaultLabToModel());

// A blendshape rig for one technique: neutral plus weighted deltas (3 x V each, mm).
struct Rig {
  Eigen::Matrix3Xf neutral;
  std::vector<Eigen::Matrix3Xf> deltas;  // one per weight
};

// The rig of technique A: the scan model's shapes for `aus` (labels of the weights).
// Throws InputError naming an AU of the basis that the scan model lacks.
Rig RigForAus(const model::BlendshapeModel& scan, const std::vector<std::string>& aus,
              const std::string& model_name);

// The rig of technique B on the scan model: one compound peak shape, the sum of
// `peak_weights` (K, technique A's weights at the expression's peak) times rig_a's K
// deltas, then the blink delta (3 x V, mm) when `blink` is given.
Rig CompoundPeakRig(const Rig& rig_a, const Eigen::VectorXd& peak_weights,
                    const Eigen::Matrix3Xf* blink);

// Mesh (3 x V) of `rig` at weights `w` (one per delta).
Eigen::Matrix3Xf Pose(const Rig& rig, const Eigen::VectorXd& w);

}  // namespace facestudy::retarget
