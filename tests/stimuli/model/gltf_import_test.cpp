// glTF faces as --model reads them: facestudy's own .glb read back exactly, a hand-made
// .gltf with ARKit names, a sparse target and a node transform, and the bad input that
// must be refused with one line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "facestudy/common/input_error.h"
#include "stimuli/actors/face_model_input.h"
#include "stimuli/model/gltf_export.h"
#include "stimuli/model/gltf_import.h"
#include "tests/temp_dir.h"

namespace facestudy::model {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string Base64(const std::string& bytes) {
  static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v =
        (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8) | uint8_t(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out.push_back(a[(v >> s) & 63]);
  }
  if (i < bytes.size()) {
    uint32_t v = uint8_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= uint8_t(bytes[i + 1]) << 8;
    out.push_back(a[(v >> 18) & 63]);
    out.push_back(a[(v >> 12) & 63]);
    out.push_back(i + 1 < bytes.size() ? a[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

// A .gltf document under construction: floats and indices appended to one buffer.
struct Doc {
  std::string bin;
  json j = {{"asset", {{"version", "2.0"}}},
            {"bufferViews", json::array()},
            {"accessors", json::array()}};
  int Add(const std::vector<float>& v, const char* type) {
    const int comps = std::string(type) == "VEC3" ? 3 : std::string(type) == "VEC2" ? 2 : 1;
    j["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", v.size() * 4}});
    bin.append(reinterpret_cast<const char*>(v.data()), v.size() * 4);
    j["accessors"].push_back({{"bufferView", j["bufferViews"].size() - 1},
                              {"componentType", 5126},
                              {"count", v.size() / comps},
                              {"type", type}});
    return static_cast<int>(j["accessors"].size()) - 1;
  }
  int AddIndices(const std::vector<uint16_t>& v) {
    j["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", v.size() * 2}});
    bin.append(reinterpret_cast<const char*>(v.data()), v.size() * 2);
    while (bin.size() % 4) bin.push_back('\0');
    j["accessors"].push_back({{"bufferView", j["bufferViews"].size() - 1},
                              {"componentType", 5123},
                              {"count", v.size()},
                              {"type", "SCALAR"}});
    return static_cast<int>(j["accessors"].size()) - 1;
  }
  std::string Text() {
    json d = j;
    d["buffers"] = {{{"byteLength", bin.size()},
                     {"uri", "data:application/octet-stream;base64," + Base64(bin)}}};
    return d.dump();
  }
};

// A 200 mm wide quad (in metres) with `names.size()` targets: target k moves vertex k
// (mod 4) by 1 cm in y.
Doc Quad(const std::vector<std::string>& names) {
  Doc d;
  const int pos = d.Add({-0.1f, -0.1f, 0, 0.1f, -0.1f, 0, 0.1f, 0.1f, 0, -0.1f, 0.1f, 0}, "VEC3");
  const int idx = d.AddIndices({0, 1, 2, 0, 2, 3});
  json targets = json::array();
  for (size_t k = 0; k < names.size(); ++k) {
    std::vector<float> t(12, 0.0f);
    t[3 * (k % 4) + 1] = 0.01f;
    targets.push_back({{"POSITION", d.Add(t, "VEC3")}});
  }
  json prim = {{"attributes", {{"POSITION", pos}}}, {"indices", idx}};
  if (!targets.empty()) prim["targets"] = targets;
  d.j["meshes"] = {{{"primitives", {prim}}, {"extras", {{"targetNames", names}}}}};
  d.j["nodes"] = {{{"mesh", 0}}};
  return d;
}

class GltfImport : public test::TempDir {
 protected:
  // The message of the InputError that reading `path` as --model throws ("" if none).
  static std::string Refusal(const fs::path& path) {
    try {
      actors::ReadFaceModel(path, LengthUnit::kMm);
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      EXPECT_EQ(e.file(), path.string());
      return e.what();
    }
    return "";
  }
};

TEST_F(GltfImport, OwnGlbReadsBackWithItsTopologyAndSeams) {
  TriangleMesh m;
  m.vertices.resize(3, 4);
  m.vertices << 0, 100, 100, 0, 0, 0, 80, 80, 0, 0, 0, 0;  // mm
  m.faces.resize(3, 2);
  m.faces << 0, 0, 1, 2, 2, 3;
  m.uvs.resize(2, 6);  // the edge 0-2 is a UV seam: its two triangles use other UVs
  m.uvs << 0, 0.5, 0.5, 0.6, 0.6, 1, 0, 0, 1, 0, 1, 1;
  m.face_uvs.resize(3, 2);
  m.face_uvs << 0, 3, 1, 4, 2, 5;
  m.part_names = {"face", "eyeball_sclera_left"};  // one primitive and material each
  m.face_parts = {0, 1};
  Eigen::Matrix3Xf d = Eigen::Matrix3Xf::Zero(3, 4);
  d(1, 2) = 5;  // 5 mm
  WriteGlb(dir_ / "own.glb", m, {"AU12"}, {d}, {}, "", "own");
  const GltfMorphMesh g = ReadGltfMorphMesh(dir_ / "own.glb");
  ASSERT_EQ(g.neutral.vertex_count(), 4);  // 6 glTF vertices welded back to 4
  EXPECT_EQ(g.neutral.faces, m.faces);
  EXPECT_EQ(g.neutral.part_names, m.part_names);  // the parts come back (--eyes none needs them)
  EXPECT_EQ(g.neutral.face_parts, m.face_parts);
  EXPECT_LT((g.neutral.vertices * 1000 - m.vertices).norm(), 1e-4);
  ASSERT_EQ(g.target_names, std::vector<std::string>{"AU12"});
  EXPECT_LT((g.deltas[0] * 1000 - d.cast<double>()).norm(), 1e-4);
  for (int f = 0; f < 2; ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_LT((g.neutral.uvs.col(g.neutral.face_uvs(k, f)) - m.uvs.col(m.face_uvs(k, f))).norm(),
                1e-6);
}

TEST_F(GltfImport, ArkitNamesBuildTheFacsTableEntries) {
  Doc d = Quad({"Face.mouthSmileLeft", "mouthSmileRight", "jawOpen", "cheekPuff", "eyeLookUpLeft",
                "tongueOut"});
  d.j["nodes"][0]["scale"] = {1.5, 1.5, 1.5};  // 300 mm wide in the scene
  const BlendshapeModel m = actors::ReadFaceModel(Write("a.gltf", d.Text()), LengthUnit::kMm);
  const std::vector<std::string>& warnings = m.warnings;
  EXPECT_NEAR(m.neutral.vertices(0, 1), 150.0, 1e-4);  // the node's scale, in mm
  const std::vector<std::string> want{"AU12", "AU12L", "AU12R", "AU13", "AU26", "AU27"};
  EXPECT_EQ(m.labels, want);
  const auto at = [&](const char* l) { return m.deltas[static_cast<size_t>(m.Find(l))]; };
  EXPECT_NEAR(at("AU12")(1, 0), 15.0, 1e-4);  // both smiles: vertices 0 and 1 up 1.5 cm
  EXPECT_NEAR(at("AU12")(1, 1), 15.0, 1e-4);
  EXPECT_NEAR(at("AU12L")(1, 1), 0.0, 1e-9);
  EXPECT_NEAR(at("AU26")(1, 2), 0.4 * 15.0, 1e-4);  // a relaxed jaw drop: jawOpen at 0.4
  EXPECT_NEAR(at("AU13")(1, 3), 15.0, 1e-4);        // ARKit's bilateral cheekPuff
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("tongueOut"), std::string::npos);
  // eyeLookUpLeft is no AU: a look shape for the lids (mesh.h), in mm as the AUs are.
  ASSERT_EQ(m.look_labels, std::vector<std::string>{"eyeLookUp_L"});
  EXPECT_NEAR(m.look_deltas[0].cwiseAbs().maxCoeff(), 15.0, 1e-4);
}

TEST_F(GltfImport, LookTargetsInAnySpellingAreLookShapesAndTwoOfOneAreRefused) {
  Doc d = Quad({"jawOpen", "EyeLookDownLeft", "eyelookin_r"});
  const BlendshapeModel m = actors::ReadFaceModel(Write("l.gltf", d.Text()), LengthUnit::kMm);
  EXPECT_EQ(m.look_labels, (std::vector<std::string>{"eyeLookDown_L", "eyeLookIn_R"}));
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();  // kept, so not "left out"
  Doc twice = Quad({"jawOpen", "eyeLookDownLeft", "eyeLookDown_L"});
  try {
    actors::ReadFaceModel(Write("t.gltf", twice.Text()), LengthUnit::kMm);
    FAIL() << "two targets of one look shape were read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two morph targets are eyeLookDown_L"), std::string::npos)
        << e.what();
  }
}

TEST_F(GltfImport, ASparseTargetIsRead) {
  Doc d = Quad({"AU01"});
  // Replace the target by a sparse accessor: vertex 3 moves 1 cm in x.
  const int values = d.Add({0.01f, 0, 0}, "VEC3");
  d.AddIndices({3});
  const int index_view = static_cast<int>(d.j["bufferViews"].size()) - 1;
  d.j["accessors"].push_back(
      {{"componentType", 5126},
       {"count", 4},
       {"type", "VEC3"},
       {"sparse",
        {{"count", 1},
         {"indices", {{"bufferView", index_view}, {"componentType", 5123}}},
         {"values", {{"bufferView", d.j["accessors"][values]["bufferView"]}}}}}});
  d.j["meshes"][0]["primitives"][0]["targets"][0]["POSITION"] = d.j["accessors"].size() - 1;
  const BlendshapeModel m = actors::ReadFaceModel(Write("s.gltf", d.Text()), LengthUnit::kMm);
  EXPECT_NEAR(m.deltas[0](0, 3), 10.0, 1e-4);
  EXPECT_NEAR(m.deltas[0].col(0).norm(), 0.0, 1e-9);
}

TEST_F(GltfImport, BadInputIsRefusedWithOneLine) {
  EXPECT_NE(Refusal(Write("none.gltf", Quad({}).Text())).find("no mesh has morph targets"),
            std::string::npos);
  EXPECT_NE(Refusal(Write("names.gltf", Quad({"smirk", "frown2"}).Text())).find("smirk, frown2"),
            std::string::npos);
  Doc twice = Quad({"AU12", "au12"});
  EXPECT_NE(Refusal(Write("twice.gltf", twice.Text())).find("two morph targets are AU12"),
            std::string::npos);
  Doc count = Quad({"AU12"});
  count.j["meshes"][0]["primitives"][0]["targets"][0]["POSITION"] = count.Add({0, 0, 0}, "VEC3");
  EXPECT_NE(Refusal(Write("count.gltf", count.Text())).find("1 vertices, but the primitive has 4"),
            std::string::npos);
  Doc lines = Quad({"AU12"});
  lines.j["meshes"][0]["primitives"][0]["mode"] = 1;
  EXPECT_NE(Refusal(Write("lines.gltf", lines.Text())).find("not a triangle list"),
            std::string::npos);
  // Found by fuzz_gltf: signed indices (UB when made unsigned) and a mesh of no vertices
  // (a maximum over nothing).
  Doc signed_idx = Quad({"AU12"});
  signed_idx.j["accessors"][1]["componentType"] = 5122;
  EXPECT_NE(Refusal(Write("signed.gltf", signed_idx.Text())).find("not unsigned integers"),
            std::string::npos);
  Doc empty = Quad({"AU12"});
  empty.j["accessors"][0]["count"] = 0;
  empty.j["meshes"][0]["primitives"][0].erase("indices");
  empty.j["meshes"][0]["primitives"][0]["targets"][0]["POSITION"] = 0;
  EXPECT_NE(Refusal(Write("empty.gltf", empty.Text())).find("has no triangles"), std::string::npos);
  Doc cm = Quad({"AU12"});
  cm.j["nodes"][0]["scale"] = {100, 100, 100};  // written in cm
  EXPECT_NE(Refusal(Write("cm.gltf", cm.Text())).find("read as cm it would be 200 mm"),
            std::string::npos);
  Doc past = Quad({"AU12"});
  past.j["accessors"][0]["count"] = 40;
  EXPECT_NE(Refusal(Write("past.gltf", past.Text())).find("runs past"), std::string::npos);
  Doc outside = Quad({"AU12"});
  json text = json::parse(outside.Text());
  text["buffers"][0]["uri"] = "../secret.bin";
  EXPECT_NE(Refusal(Write("out.gltf", text.dump())).find("outside the folder"), std::string::npos);
  text["buffers"][0]["uri"] = "/etc/passwd";
  EXPECT_NE(Refusal(Write("abs.gltf", text.dump())).find("not relative"), std::string::npos);
  text["buffers"][0]["uri"] = "data:application/octet-stream;base64,AB$=";
  EXPECT_NE(Refusal(Write("b64.gltf", text.dump())).find("broken base64"), std::string::npos);
  text["buffers"][0]["byteLength"] = "many";
  EXPECT_NE(Refusal(Write("type.gltf", text.dump())).find("byteLength"), std::string::npos);
  EXPECT_NE(Refusal(Write("v1.gltf", R"({"asset":{"version":"1.0"}})")).find("not a glTF 2"),
            std::string::npos);
  EXPECT_NE(Refusal(Write("junk.glb", "glTF\x02")).find("shorter than"), std::string::npos);
  const std::string glb("glTF\x02\0\0\0\x40\0\0\0\0\0\0\0JSON", 20);
  EXPECT_NE(Refusal(Write("short.glb", glb)).find("header gives a length of 64"),
            std::string::npos);
}

}  // namespace
}  // namespace facestudy::model
