#include "stimuli/retarget/retarget.h"

#include <cassert>

#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"

namespace facestudy::retarget {

Eigen::Matrix3d DefaultLabToModel() {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  return r;
}

std::vector<Eigen::Isometry3d> ModelHeadMotion(const std::vector<Eigen::Isometry3d>& head_to_lab,
                                               const Eigen::Vector3d& c, const Eigen::Matrix3d& r) {
  std::vector<Eigen::Isometry3d> out;
  if (head_to_lab.empty()) return out;
  const Eigen::Isometry3d inv0 = head_to_lab.front().inverse();
  for (const auto& t : head_to_lab) {
    const Eigen::Isometry3d d = t * inv0;  // lab-frame motion since frame 0
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    m.linear() = r * d.linear() * r.transpose();
    m.translation() = r * (d.linear() * c + d.translation() - c);
    out.push_back(m);
  }
  return out;
}

Rig RigForAus(const model::BlendshapeModel& scan, const std::vector<std::string>& aus,
              const std::string& model_name) {
  Rig rig;
  rig.neutral = scan.neutral.vertices.cast<float>();
  for (const auto& a : aus) {
    const int k = scan.Find(a);
    if (k < 0)
      throw InputError(model_name, 0,
                       "the scan model has no shape for " + a + " of the basis (add " + a +
                           ".obj or leave it out with " + OptionField("aus") + ")");
    rig.deltas.push_back(scan.deltas[k].cast<float>());
  }
  return rig;
}

Eigen::Matrix3Xf Pose(const Rig& rig, const Eigen::VectorXd& w) {
  Eigen::Matrix3Xf v = rig.neutral;
  for (size_t k = 0; k < rig.deltas.size(); ++k)
    if (w[static_cast<Eigen::Index>(k)] != 0)
      v += static_cast<float>(w[static_cast<Eigen::Index>(k)]) * rig.deltas[k];
  return v;
}

Rig CompoundPeakRig(const Rig& rig_a, const Eigen::VectorXd& peak_weights,
                    const Eigen::Matrix3Xf* blink) {
  assert(static_cast<size_t>(peak_weights.size()) == rig_a.deltas.size());
  Rig b;
  b.neutral = rig_a.neutral;
  Eigen::Matrix3Xf compound = Eigen::Matrix3Xf::Zero(3, rig_a.neutral.cols());
  for (size_t k = 0; k < rig_a.deltas.size(); ++k)
    compound += static_cast<float>(peak_weights[static_cast<Eigen::Index>(k)]) * rig_a.deltas[k];
  b.deltas.push_back(compound);
  if (blink) b.deltas.push_back(*blink);
  return b;
}

}  // namespace facestudy::retarget
