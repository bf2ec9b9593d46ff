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

// Shapes are rows x columns: V vertices, K weights, F frames. Units: mm. Frames: the
// lab (capture) frame, z up, and the model frame, y up and z towards the viewer.

// Rotation from the lab frame to the model frame (3 x 3). The default is the usual
// optical-capture convention (z up, the actor facing -y): model x = lab x, model y =
// lab z, model z = -lab y.
Eigen::Matrix3d DefaultLabToModel();

// The rigid motion of the head in the model frame since frame 0.
// Inputs:
//   head_to_lab      F poses: reference head frame -> lab frame (mm)
//   face_centre_lab  3: the lab position (mm) of the point that maps to the model origin
//   lab_to_model     3 x 3 rotation, lab -> model
// Outputs: F motions M_f in the model frame, x_model(f) = M_f * x_model(0); M_0 = I.
std::vector<Eigen::Isometry3d> ModelHeadMotion(
    const std::vector<Eigen::Isometry3d>& head_to_lab, const Eigen::Vector3d& face_centre_lab,
    const Eigen::Matrix3d& lab_to_model = DefaultLabToModel());

// A blendshape rig for one technique, in the model frame (mm).
struct Rig {
  Eigen::Matrix3Xf neutral;              // 3 x V
  std::vector<Eigen::Matrix3Xf> deltas;  // K of 3 x V, one per weight
};

// The rig of technique A.
// Inputs: scan, the scan model (3 x V neutral, labelled 3 x V deltas, mm); aus, K labels
// in the order of the weights; model_name, for messages.
// Outputs: the rig with the K shapes of `aus`. Throws InputError naming an AU of the
// basis that the scan model lacks.
Rig RigForAus(const model::BlendshapeModel& scan, const std::vector<std::string>& aus,
              const std::string& model_name);

// The rig of technique B.
// Inputs: rig_a, technique A's rig (K deltas); peak_weights, K: technique A's weights at
// the expression's peak (the blink weight zeroed); blink, 3 x V or null.
// Outputs: a rig of 1 delta (the compound peak shape, sum_k peak_weights_k x delta_k)
// and, with `blink`, a second (the blink).
Rig CompoundPeakRig(const Rig& rig_a, const Eigen::VectorXd& peak_weights,
                    const Eigen::Matrix3Xf* blink);

// The mesh of `rig` at weights `w` (K, one per delta): neutral + sum_k w_k delta_k, 3 x V.
Eigen::Matrix3Xf Pose(const Rig& rig, const Eigen::VectorXd& w);

}  // namespace facestudy::retarget
