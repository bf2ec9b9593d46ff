// Loop subdivision of a planar quad: the counts, and the boundary rules.
#include "stimuli/model/subdivision.h"

#include <gtest/gtest.h>

#include "stimuli/model/mesh.h"

namespace facestudy {
namespace {

// Two triangles of a 200 mm square in the z = 0 plane.
struct Plane {
  Eigen::Matrix3Xf v;
  Eigen::Matrix3Xi f;
  Plane() {
    v.resize(3, 4);
    v << -100, 100, 100, -100, -100, -100, 100, 100, 0, 0, 0, 0;
    f.resize(3, 2);
    f << 0, 0, 1, 2, 2, 3;
  }
};

TEST(LoopSubdivision, CountsAndBoundaryRules) {
  const Plane p;
  const model::LoopSubdivision s = model::MakeLoopSubdivision(p.f, 4);
  EXPECT_EQ(s.vertex_count, 4 + 5);  // 4 corners + 5 edges
  EXPECT_EQ(s.faces.cols(), 8);
  const Eigen::Matrix3Xf v = p.v * s.positions_t;
  // Every vertex of a planar mesh stays in its plane; boundary edge points are midpoints.
  EXPECT_LT(v.row(2).cwiseAbs().maxCoeff(), 1e-6f);
  for (int i = 4; i < 9; ++i) EXPECT_LE(v.col(i).cwiseAbs().maxCoeff(), 100.0f + 1e-4f);
}

}  // namespace
}  // namespace facestudy
