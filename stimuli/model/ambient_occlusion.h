#pragma once
// Ambient occlusion per vertex, baked once on a neutral mesh: the share of a hemisphere
// of directions around each vertex normal that leaves the mesh unobstructed within a
// reach. The mesh is voxelised; rays march through the voxels. Used as the "soft
// shadows" of the paper's rendering (folds of the lids, nostrils, the mouth corners).

#include <Eigen/Core>

namespace facestudy::model {

struct AmbientOcclusionOptions {
  double voxel_mm = 1.5;   // grid spacing
  double reach_mm = 40.0;  // rays stop after this distance
  int rays = 48;           // per vertex, cosine-weighted over the hemisphere
};

// Inputs: vertices 3 x V (mm), faces 3 x F, normals 3 x V (unit, outward).
// Output: V values in [0, 1]: 1 = nothing in the way, 0 = fully enclosed.
Eigen::VectorXf VertexAmbientOcclusion(const Eigen::Matrix3Xf& vertices,
                                       const Eigen::Matrix3Xi& faces,
                                       const Eigen::Matrix3Xf& normals,
                                       const AmbientOcclusionOptions& options = {});

}  // namespace facestudy::model
