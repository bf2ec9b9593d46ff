#pragma once
// The mesh a renderer draws, as a fixed linear map from a model's vertices: either one
// step of Loop subdivision (for coarse meshes; subdivision.h) or the model's own
// triangles with each vertex split where its texture coordinates differ between faces
// (UV seams: ICT's head has 28,911 UVs on 25,959 vertices). Faces can be left out (the
// eyeballs for `--eyes none`). Built once per topology, applied to every frame.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "stimuli/model/mesh.h"

namespace facestudy::model {

struct RenderTopology {
  Eigen::SparseMatrix<float> positions_t;  // V x V' (drawn positions = positions x this)
  Eigen::Matrix3Xi faces;                  // 3 x F' vertex indices into the V' drawn vertices
  Eigen::Matrix2Xf uvs;                    // 2 x V' texture coordinates
  // Normals of a seam split are computed on the model's own triangles (3 x F over V, the
  // faces kept) and then mapped, so a seam shows no crease; empty for a subdivision,
  // whose normals come from the subdivided surface.
  Eigen::Matrix3Xi source_faces;
  bool subdivided = false;
  int vertex_count() const { return static_cast<int>(positions_t.cols()); }

  // Inputs: the model's positions 3 x V (mm) and their mapped 3 x V' (positions x
  // positions_t). Output: 3 x V' unit normals.
  Eigen::Matrix3Xf Normals(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xf& mapped) const;
};

// Loop subdivision of the kept faces (keep_face: #F flags, empty = all); UVs per vertex
// (the first face's UV of each vertex) subdivided linearly.
RenderTopology SubdividedTopology(const TriangleMesh& mesh, const std::vector<bool>& keep_face);

// The kept faces as they are, with vertices split at UV seams.
RenderTopology SeamSplitTopology(const TriangleMesh& mesh, const std::vector<bool>& keep_face);

}  // namespace facestudy::model
