#include "stimuli/retarget/lid_follow.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace facestudy::retarget {

namespace {

constexpr const char* kDirections[4] = {"Down", "In", "Out", "Up"};

}  // namespace

bool LidRig::valid() const {
  for (const auto& eye : vertices)
    for (const auto& v : eye)
      if (!v.empty()) return true;
  return false;
}

LidRig LidRigOf(const model::BlendshapeModel& model, const EyeRig& eyes) {
  LidRig rig;
  std::vector<bool> eyeball(static_cast<size_t>(model.neutral.vertex_count()), false);
  for (const auto& side : eyes.vertices)
    for (int v : side)
      if (v >= 0 && static_cast<size_t>(v) < eyeball.size()) eyeball[static_cast<size_t>(v)] = true;
  for (int s = 0; s < 2; ++s)
    for (int d = 0; d < 4; ++d) {
      const std::string label = std::string("eyeLook") + kDirections[d] + (s == 0 ? "_L" : "_R");
      const auto it = std::find(model.look_labels.begin(), model.look_labels.end(), label);
      if (it == model.look_labels.end()) continue;
      const Eigen::Matrix3Xd& delta =
          model.look_deltas[static_cast<size_t>(it - model.look_labels.begin())];
      if (delta.cols() != static_cast<Eigen::Index>(eyeball.size())) continue;
      std::vector<int>& moved = rig.vertices[s][d];
      for (int v = 0; v < static_cast<int>(delta.cols()); ++v)
        if (!eyeball[static_cast<size_t>(v)] && delta.col(v).cwiseAbs().maxCoeff() > 1e-4)
          moved.push_back(v);
      Eigen::Matrix3Xf& out = rig.deltas[s][d];
      out.resize(3, static_cast<Eigen::Index>(moved.size()));
      for (size_t k = 0; k < moved.size(); ++k)
        out.col(static_cast<Eigen::Index>(k)) = delta.col(moved[k]).cast<float>();
    }
  return rig;
}

std::array<std::array<float, 4>, 2> LookWeights(const Eigen::Vector4d& gaze,
                                                const Eigen::Vector2d& closure) {
  std::array<std::array<float, 4>, 2> w{};
  const double full = kLookShapeDeg * M_PI / 180;
  for (int s = 0; s < 2; ++s) {
    const double open = 1 - std::clamp(closure[s], 0.0, 1.0);
    auto weight = [&](double angle) {
      return static_cast<float>(open * std::clamp(angle / full, 0.0, 1.0));
    };
    const double yaw = gaze[2 * s], pitch = gaze[2 * s + 1];
    // yaw > 0 turns toward +x: out for the left eye, in for the right.
    const double out = s == 0 ? yaw : -yaw;
    w[s][kLookOut] = weight(out), w[s][kLookIn] = weight(-out);
    w[s][kLookUp] = weight(pitch), w[s][kLookDown] = weight(-pitch);
  }
  return w;
}

std::array<int, 2> BlinkRows(const std::vector<std::string>& aus) {
  auto row = [&](const char* label) {
    const auto it = std::find(aus.begin(), aus.end(), label);
    return it == aus.end() ? -1 : static_cast<int>(it - aus.begin());
  };
  std::array<int, 2> rows{};
  for (int s = 0; s < 2; ++s) {
    const int own = row(s == 0 ? "AU45L" : "AU45R");
    rows[static_cast<size_t>(s)] = own >= 0 ? own : row("AU45");
  }
  return rows;
}

void FollowLids(const LidRig& rig, const Eigen::Vector4d& gaze, const Eigen::Vector2d& closure,
                Eigen::Matrix3Xf& mesh) {
  const auto w = LookWeights(gaze, closure);
  for (int s = 0; s < 2; ++s)
    for (int d = 0; d < 4; ++d) {
      if (w[s][d] == 0) continue;
      const std::vector<int>& v = rig.vertices[s][d];
      for (size_t k = 0; k < v.size(); ++k)
        mesh.col(v[k]) += w[s][d] * rig.deltas[s][d].col(static_cast<Eigen::Index>(k));
    }
}

}  // namespace facestudy::retarget
