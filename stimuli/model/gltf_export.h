#pragma once
// glTF 2.0 export of an animated stimulus as one binary .glb: the neutral mesh (metres,
// y up, as the model frame), its morph targets by label, the per-frame morph weights as
// a LINEAR weights animation and the rigid head motion as translation and rotation
// animations of the mesh node, and the colour texture (PNG embedded) as the base colour of
// an alphaMode BLEND material. Opens in Blender or a three.js viewer.

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "stimuli/model/mesh.h"

namespace facestudy::model {

struct GltfAnimation {
  std::vector<double> times_s;          // N keyframe times
  Eigen::MatrixXd weights;              // targets x N
  std::vector<Eigen::Isometry3d> head;  // N rigid motions in the model frame (mm), may be empty
};

// Writes `path` (.glb) atomically. `deltas` (3 x V, mm) are the morph targets named by
// `target_names`; `texture_png` (bytes, may be empty) is embedded.
void WriteGlb(const std::filesystem::path& path, const TriangleMesh& neutral,
              const std::vector<std::string>& target_names,
              const std::vector<Eigen::Matrix3Xf>& deltas, const GltfAnimation& animation,
              const std::string& texture_png, const std::string& name);

}  // namespace facestudy::model
