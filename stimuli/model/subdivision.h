#pragma once
// One step of Loop subdivision (Loop 1987) as a fixed linear map, built once per topology
// and applied to every animated frame: new positions = old positions x S^T. Boundary
// edges and vertices (the mesh border, the lip parting line) follow the boundary rules,
// so borders stay where they are and lips stay apart. UVs are subdivided linearly.

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace facestudy::model {

struct LoopSubdivision {
  Eigen::SparseMatrix<float> positions_t;  // #V x #V' (transposed subdivision matrix)
  Eigen::SparseMatrix<float> uvs_t;        // #V x #V' (old vertices kept, edge midpoints)
  Eigen::Matrix3Xi faces;                  // 3 x 4#F
  int vertex_count = 0;                    // #V'
};

// For a manifold-with-boundary triangle mesh of `vertex_count` vertices.
LoopSubdivision MakeLoopSubdivision(const Eigen::Matrix3Xi& faces, int vertex_count);

}  // namespace facestudy::model
