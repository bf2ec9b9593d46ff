#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "facestudy/common/input_error.h"
#include "stimuli/model/ambient_occlusion.h"
#include "stimuli/model/face_asset.h"
#include "stimuli/model/facexmodel_convert.h"
#include "stimuli/model/obj.h"
#include "stimuli/model/render_topology.h"
#include "tests/temp_dir.h"

namespace facestudy::model {
namespace {
namespace fs = std::filesystem;

FaceAsset Tiny() {
  FaceAsset a;
  a.neutral.resize(3, 4);
  a.neutral << 0, 10, 10, 0, 0, 0, 10, 10, 0, 0, 0, 1;
  a.uvs.resize(2, 5);
  a.uvs << 0, 1, 1, 0, 0.5, 0, 0, 1, 1, 0.5;
  a.faces.resize(3, 2);
  a.faces << 0, 0, 1, 2, 2, 3;
  a.face_uvs.resize(3, 2);
  a.face_uvs << 0, 4, 1, 2, 2, 3;
  a.parts = {{"face", 0, 1}, {"teeth", 1, 1}};
  a.landmarks = {0, 3};
  SparseDelta d;
  d.name = "jawOpen";
  d.vertices = {1, 3};
  d.displacement.resize(3, 2);
  d.displacement << 0.5, -2, 0, 0, -30, 0.001;
  a.shapes.push_back(d);
  d.name = "identity000";
  a.identities.push_back(d);
  return a;
}

TEST(FaceAsset, RoundTripWithinTheQuantisation) {
  const FaceAsset a = Tiny();
  const std::string bytes = SerializeFaceAsset(a);
  const FaceAsset b = ParseFaceAsset(bytes, "tiny");
  EXPECT_EQ(SerializeFaceAsset(b), bytes);  // the same bytes again
  EXPECT_TRUE(b.neutral.isApprox(a.neutral));
  EXPECT_EQ(b.faces, a.faces);
  EXPECT_EQ(b.face_uvs, a.face_uvs);
  ASSERT_EQ(b.parts.size(), 2u);
  EXPECT_EQ(b.parts[1].name, "teeth");
  EXPECT_EQ(b.landmarks, a.landmarks);
  ASSERT_NE(b.FindShape("jawOpen"), nullptr);
  const float scale = 30.0f / 32767;
  EXPECT_LE((b.shapes[0].displacement - a.shapes[0].displacement).cwiseAbs().maxCoeff(),
            scale / 2 + 1e-6f);
  Eigen::Matrix3Xf p = b.neutral;
  b.shapes[0].AddTo(p, 0.5f);
  EXPECT_NEAR(p(2, 1), -15, 1e-3);  // vertex 1 moves -30 mm in z at full weight
}

TEST(FaceAsset, TruncatedOrForeignBytesAreRefusedWithThePlace) {
  const std::string bytes = SerializeFaceAsset(Tiny());
  for (size_t cut : {size_t(3), size_t(40), bytes.size() / 2, bytes.size() - 1}) {
    try {
      ParseFaceAsset(bytes.substr(0, cut), "cut.fsface");
      ADD_FAILURE() << "accepted " << cut << " bytes";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cut.fsface: byte"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(ParseFaceAsset("OBJ file" + bytes.substr(8), "x"), InputError);
  EXPECT_THROW(ParseFaceAsset(bytes + "x", "x"), InputError);
}

TEST(FaceXModelConverter, AnIncompleteFolderNamesTheFile) {
  const fs::path dir = test::TempPath("facexmodel");
  fs::create_directories(dir);
  try {
    ConvertFaceXModel(dir, {});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("generic_neutral_mesh.obj: is missing"), std::string::npos)
        << e.what();
  }
  std::ofstream(dir / "generic_neutral_mesh.obj")
      << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n";
  try {
    ConvertFaceXModel(dir, {});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has 3 vertices, not ICT's 26719"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
  EXPECT_EQ(FaceXModelExpressionNames().size(), 53u);
}

TEST(RenderTopology, SeamSplitDuplicatesVerticesWhoseUvsDiffer) {
  const FaceAsset a = Tiny();
  TriangleMesh m;
  m.vertices = a.neutral.cast<double>();
  m.faces = a.faces;
  m.uvs = a.uvs.cast<double>();
  m.face_uvs = a.face_uvs;
  // Vertex 0 has UV 0 in the first face and UV 4 in the second: one seam vertex.
  const RenderTopology t = SeamSplitTopology(m, {});
  EXPECT_EQ(t.vertex_count(), 5);
  EXPECT_EQ(t.faces.cols(), 2);
  const Eigen::Matrix3Xf drawn = a.neutral * t.positions_t;
  for (int f = 0; f < 2; ++f)
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(drawn.col(t.faces(k, f)).isApprox(a.neutral.col(a.faces(k, f))));
      EXPECT_TRUE(t.uvs.col(t.faces(k, f)).isApprox(a.uvs.col(a.face_uvs(k, f))));
    }
  // Normals are the model's: both copies of the seam vertex get the same one.
  const Eigen::Matrix3Xf n = t.Normals(a.neutral, drawn);
  EXPECT_TRUE(n.col(t.faces(0, 0)).isApprox(n.col(t.faces(0, 1))));
  // Left-out faces are not drawn.
  EXPECT_EQ(SeamSplitTopology(m, {true, false}).faces.cols(), 1);
}

TEST(AmbientOcclusion, OpenPlaneIsUnoccludedAndACornerIsNot) {
  // A floor (z = 0) and a wall (x = 0) meeting at a right angle, 40 mm each.
  Eigen::Matrix3Xf v(3, 6);
  v << 0, 40, 40, 0, 0, 0,  //
      0, 0, 40, 40, 0, 40,  //
      0, 0, 0, 0, 40, 40;
  Eigen::Matrix3Xi f(3, 4);
  f << 0, 0, 0, 0, 1, 2, 3, 5, 2, 3, 5, 4;
  Eigen::Matrix3Xf n(3, 6);
  n << 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 0, 0;
  const Eigen::VectorXf ao = VertexAmbientOcclusion(v, f, n);
  EXPECT_GT(ao[2], 0.9f);   // far corner of the floor: open sky
  EXPECT_LT(ao[0], 0.75f);  // where floor meets wall: a quarter of the view is wall
}

TEST(ObjGroups, PartsRoundTrip) {
  TriangleMesh m;
  m.vertices = Tiny().neutral.cast<double>();
  m.faces = Tiny().faces;
  m.part_names = {"face", "teeth"};
  m.face_parts = {0, 1};
  const TriangleMesh r = ParseObj(SerializeObj(m), "groups.obj");
  EXPECT_EQ(r.part_names, m.part_names);
  EXPECT_EQ(r.face_parts, m.face_parts);
  EXPECT_TRUE(ParseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "x").part_names.empty());
}

}  // namespace
}  // namespace facestudy::model
