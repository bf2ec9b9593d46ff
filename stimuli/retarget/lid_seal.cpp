#include "stimuli/retarget/lid_seal.h"

#include <algorithm>
#include <set>
#include <string>

namespace facestudy::retarget {

namespace {

// Vertices of the faces of every part whose name starts with "eyelashes".
std::set<int> LashVertices(const model::TriangleMesh& m) {
  std::set<int> out;
  if (m.face_parts.size() != static_cast<size_t>(m.face_count())) return out;
  for (int f = 0; f < m.face_count(); ++f) {
    const std::string& part =
        m.part_names[static_cast<size_t>(m.face_parts[static_cast<size_t>(f)])];
    if (part.rfind("eyelashes", 0) == 0)
      for (int k = 0; k < 3; ++k) out.insert(m.faces(k, f));
  }
  return out;
}

// Eye `s`'s blink delta (3 x V, mm): AU45L / AU45R, else AU45 on its side of x = 0.
Eigen::Matrix3Xd BlinkDelta(const model::BlendshapeModel& model, int s) {
  const int own = model.Find(s == 0 ? "AU45L" : "AU45R");
  if (own >= 0) return model.deltas[static_cast<size_t>(own)];
  const int both = model.Find("AU45");
  if (both < 0) return {};
  Eigen::Matrix3Xd d = model.deltas[static_cast<size_t>(both)];
  for (Eigen::Index v = 0; v < d.cols(); ++v)
    if ((s == 0) != (model.neutral.vertices(0, v) > 0)) d.col(v).setZero();
  return d;
}

}  // namespace

LidSeal LidSealOf(const model::BlendshapeModel& model) {
  LidSeal seal;
  const std::set<int> lashes = LashVertices(model.neutral);
  const Eigen::Matrix3Xd& n = model.neutral.vertices;
  for (int s = 0; s < 2; ++s) {
    const Eigen::Matrix3Xd d = BlinkDelta(model, s);
    if (d.cols() != n.cols()) continue;
    double most = 0;  // of the lid; the lashes move further (ICT's swing 18 mm, the lid 8)
    for (Eigen::Index v = 0; v < d.cols(); ++v)
      if (!lashes.count(static_cast<int>(v))) most = std::max(most, d.col(v).norm());
    if (!(most > 0)) continue;
    std::vector<int> margin;  // the lid the blink moves most: its lashes' roots
    for (Eigen::Index v = 0; v < d.cols(); ++v) {
      const int i = static_cast<int>(v);
      const double moved = d.col(v).norm();
      if (lashes.count(i) || moved < 1e-3 * most) continue;
      seal.lid[s].push_back(i);
      if (moved > 0.8 * most) margin.push_back(i);
    }
    seal.lid_delta[s].resize(3, static_cast<Eigen::Index>(seal.lid[s].size()));
    for (size_t k = 0; k < seal.lid[s].size(); ++k)
      seal.lid_delta[s].col(static_cast<Eigen::Index>(k)) = d.col(seal.lid[s][k]).cast<float>();
    double lash_most = 0;  // the upper lashes ride with the lid; the lower ones stay
    for (int l : lashes)
      if ((s == 0) == (n(0, l) > 0)) lash_most = std::max(lash_most, d.col(l).norm());
    for (int l : lashes) {
      if ((s == 0) != (n(0, l) > 0) || margin.empty() || d.col(l).norm() < 0.5 * lash_most)
        continue;
      int best = margin.front();
      for (int m : margin)
        if ((n.col(m) - n.col(l)).squaredNorm() < (n.col(best) - n.col(l)).squaredNorm()) best = m;
      seal.lash[s].push_back(l), seal.root[s].push_back(best);
    }
  }
  return seal;
}

double SealRamp(double closure) {
  const double t = std::clamp((closure - kSealFrom) / (1.0 - kSealFrom), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

void SealLids(const LidSeal& seal, const Eigen::Vector2d& closure, Eigen::Matrix3Xf& mesh) {
  for (int s = 0; s < 2; ++s) {
    const float fold = static_cast<float>(std::clamp(closure[s], 0.0, 1.0));
    for (size_t k = 0; k < seal.lash[s].size(); ++k) {
      const Eigen::Vector3f root = mesh.col(seal.root[s][k]);
      mesh.col(seal.lash[s][k]) = root + (1 - fold) * (mesh.col(seal.lash[s][k]) - root);
    }
    const float r = static_cast<float>(SealRamp(closure[s]));
    if (r <= 0) continue;
    for (size_t k = 0; k < seal.lid[s].size(); ++k)
      mesh.col(seal.lid[s][k]) += static_cast<float>(kSealOvershoot) * r *
                                  seal.lid_delta[s].col(static_cast<Eigen::Index>(k));
  }
}

}  // namespace facestudy::retarget
