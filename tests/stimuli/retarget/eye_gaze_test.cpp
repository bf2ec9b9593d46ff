// Eyes that move: the sphere fit's known answer, the rig of a mesh's named eyeball parts,
// a rotation that moves only the eyes and keeps their shape, the signs of yaw and pitch,
// and a camera-frame gaze turned into the head's.
#include "stimuli/retarget/eye_gaze.h"

#include <gtest/gtest.h>

#include <cmath>

namespace facestudy::retarget {
namespace {

// An octahedron of radius r about c, as 6 vertices and 8 faces appended to `m` in part
// `part`.
void AddBall(model::TriangleMesh& m, const Eigen::Vector3d& c, double r, const std::string& part) {
  const int v0 = m.vertex_count();
  Eigen::Matrix3Xd v(3, v0 + 6);
  v.leftCols(v0) = m.vertices;
  const Eigen::Vector3d d[6] = {{r, 0, 0},  {-r, 0, 0}, {0, r, 0},
                                {0, -r, 0}, {0, 0, r},  {0, 0, -r}};
  for (int k = 0; k < 6; ++k) v.col(v0 + k) = c + d[k];
  m.vertices = v;
  const int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                       {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  Eigen::Matrix3Xi faces(3, m.face_count() + 8);
  faces.leftCols(m.face_count()) = m.faces;
  m.part_names.push_back(part);
  for (int k = 0; k < 8; ++k) {
    faces.col(m.face_count() + k) << v0 + f[k][0], v0 + f[k][1], v0 + f[k][2];
    m.face_parts.push_back(static_cast<int>(m.part_names.size()) - 1);
  }
  m.faces = faces;
}

model::TriangleMesh TwoEyes() {
  model::TriangleMesh m;
  m.vertices.resize(3, 0);
  m.faces.resize(3, 0);
  AddBall(m, {0, 0, 0}, 50, "face");
  AddBall(m, {31, 35, 10}, 12, "eyeball_sclera_left");
  AddBall(m, {-31, 35, 10}, 12, "eyeball_sclera_right");
  return m;
}

TEST(EyeGaze, SphereCentreIsTheKnownCentre) {
  model::TriangleMesh m;
  m.vertices.resize(3, 0);
  m.faces.resize(3, 0);
  AddBall(m, {1, -2, 3}, 5, "x");
  EXPECT_LT((SphereCentre(m.vertices, {0, 1, 2, 3, 4, 5}) - Eigen::Vector3d(1, -2, 3)).norm(),
            1e-9);
}

TEST(EyeGaze, TheRigHoldsEachEyeAndItsCentre) {
  const EyeRig rig = EyeRigOf(TwoEyes());
  ASSERT_TRUE(rig.valid());
  EXPECT_EQ(rig.vertices[0], (std::vector<int>{6, 7, 8, 9, 10, 11}));  // left: the actor's, +x
  EXPECT_EQ(rig.vertices[1], (std::vector<int>{12, 13, 14, 15, 16, 17}));
  EXPECT_LT((rig.centre[0] - Eigen::Vector3f(31, 35, 10)).norm(), 1e-4);
  model::TriangleMesh one = TwoEyes();
  one.part_names[2] = "eyelashes_right";  // one eye only: no rig
  EXPECT_FALSE(EyeRigOf(one).valid());
  model::TriangleMesh plain = TwoEyes();
  plain.face_parts.clear(), plain.part_names.clear();
  EXPECT_FALSE(EyeRigOf(plain).valid());
}

TEST(EyeGaze, RotationMovesOnlyTheEyesWithTheHeaderSigns) {
  const model::TriangleMesh m = TwoEyes();
  const EyeRig rig = EyeRigOf(m);
  const Eigen::Matrix3Xf before = m.vertices.cast<float>();
  Eigen::Matrix3Xf after = before;
  const double a = 0.2;  // rad
  RotateEyes(rig, Eigen::Vector4d(a, 0, a, 0), after);
  for (int v = 0; v < 6; ++v) EXPECT_EQ(after.col(v), before.col(v)) << v;  // the face stays
  for (int s = 0; s < 2; ++s)
    for (int v : rig.vertices[s])
      EXPECT_NEAR((after.col(v) - rig.centre[s]).norm(), (before.col(v) - rig.centre[s]).norm(),
                  1e-4);
  // The front pole (+z, vertex 4 of each ball) turns toward +x by yaw, up by pitch.
  const Eigen::Vector3f apex = after.col(6 + 4) - rig.centre[0];
  EXPECT_NEAR(apex.x(), 12 * std::sin(a), 1e-4);
  EXPECT_NEAR(apex.z(), 12 * std::cos(a), 1e-4);
  Eigen::Matrix3Xf up = before;
  RotateEyes(rig, Eigen::Vector4d(0, a, 0, -a), up);
  EXPECT_NEAR((up.col(6 + 4) - rig.centre[0]).y(), 12 * std::sin(a), 1e-4);    // left up
  EXPECT_NEAR((up.col(12 + 4) - rig.centre[1]).y(), -12 * std::sin(a), 1e-4);  // right down
}

TEST(EyeGaze, ACameraGazeIsTurnedIntoTheHeads) {
  // Head and eyes together at the camera: the eyes look straight ahead in the head.
  const double a = 0.3;
  const Eigen::Matrix3d head = GazeRotation(a, 0);  // the head turned toward +x by a
  const Eigen::Vector4d g = HeadGazeFromCamera(Eigen::Vector4d(0, 0, 0, 0), head);
  EXPECT_NEAR(g[0], -a, 1e-12);  // the eyes turn back toward the camera
  EXPECT_NEAR(g[1], 0, 1e-12);
  const Eigen::Vector4d same = HeadGazeFromCamera(Eigen::Vector4d(a, 0, a, 0), head);
  EXPECT_NEAR(same[0], 0, 1e-12);
  EXPECT_NEAR(same[2], 0, 1e-12);
  // A frontal head: the camera's gaze, pitch from down to up.
  const Eigen::Vector4d f =
      HeadGazeFromCamera(Eigen::Vector4d(0.1, 0.2, -0.1, 0.05), Eigen::Matrix3d::Identity());
  EXPECT_NEAR(f[0], 0.1, 1e-12);
  EXPECT_NEAR(f[1], -0.2, 1e-12);
  EXPECT_NEAR(f[2], -0.1, 1e-12);
  EXPECT_NEAR(f[3], -0.05, 1e-12);
  EXPECT_EQ(HeadGazeFromHead(Eigen::Vector4d(0.1, 0.2, 0.3, 0.4)),
            Eigen::Vector4d(0.1, -0.2, 0.3, -0.4));
}

}  // namespace
}  // namespace facestudy::retarget
