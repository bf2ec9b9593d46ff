#include "stimuli/model/obj.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "facestudy/common/input_error.h"
#include "tests/temp_dir.h"

namespace facestudy::model {
namespace {
namespace fs = std::filesystem;

const char* kQuad =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n";

TEST(Obj, PolygonsAreFannedAndUvsKept) {
  const TriangleMesh m = ParseObj(kQuad, "q.obj");
  EXPECT_EQ(m.vertex_count(), 4);
  ASSERT_EQ(m.face_count(), 2);
  EXPECT_EQ(m.faces.col(1), Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(m.face_uvs.col(1), Eigen::Vector3i(0, 2, 3));
}

TEST(Obj, NegativeIndicesAreRelative) {
  const TriangleMesh m = ParseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n", "n.obj");
  EXPECT_EQ(m.faces.col(0), Eigen::Vector3i(0, 1, 2));
}

TEST(Obj, RoundTrip) {
  const TriangleMesh m = ParseObj(kQuad, "q.obj");
  const TriangleMesh r = ParseObj(SerializeObj(m), "r.obj");
  EXPECT_EQ(r.faces, m.faces);
  EXPECT_EQ(r.face_uvs, m.face_uvs);
  EXPECT_TRUE(r.vertices.isApprox(m.vertices));
}

TEST(ObjBadInput, IndexOutOfRangeNamesTheLine) {
  try {
    ParseObj("v 0 0 0\nv 1 0 0\nf 1 2 3\n", "bad.obj");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos);
  }
}

TEST(ObjBadInput, BadNumber) {
  try {
    ParseObj("v 0 0 zero\n", "bad.obj");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
  }
}

using ObjFolderTest = test::TempDir;

TEST_F(ObjFolderTest, ShapesByLabelAsDeltas) {
  Write("neutral.obj", kQuad);
  Write("AU1.obj",
        "v 0 0 1\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n");
  Write("notes.obj", kQuad);
  const BlendshapeModel m = ReadObjFolder(dir_);
  const std::vector<std::string>& warnings = m.warnings;
  ASSERT_EQ(m.labels, std::vector<std::string>{"AU01"});
  EXPECT_EQ(m.deltas[0](2, 0), 1.0);
  EXPECT_EQ(m.Find("au1"), 0);
  EXPECT_EQ(warnings.size(), 1u);
}

TEST_F(ObjFolderTest, DifferingTopologyNamesTheFile) {
  Write("neutral.obj", kQuad);
  Write("AU12L.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n");
  try {
    ReadObjFolder(dir_);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("AU12L.obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3 vertices, but neutral.obj has 4"), std::string::npos)
        << e.what();
  }
}

TEST_F(ObjFolderTest, SameCountOtherConnectivity) {
  Write("neutral.obj", kQuad);
  Write("AU02.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 4\nf 2 3 4\n");
  EXPECT_THROW(ReadObjFolder(dir_), InputError);
}

TEST(AuLabel, Canonical) {
  EXPECT_EQ(CanonicalAuLabel("AU1"), "AU01");
  EXPECT_EQ(CanonicalAuLabel("au12l"), "AU12L");
  EXPECT_EQ(CanonicalAuLabel("AU45R"), "AU45R");
  EXPECT_EQ(CanonicalAuLabel("AU123"), "");
  EXPECT_EQ(CanonicalAuLabel("AUX"), "");
  EXPECT_EQ(CanonicalAuLabel("neutral"), "");
}

}  // namespace
}  // namespace facestudy::model
