// glTF export, read back byte by byte: the GLB container, the JSON's morph targets and
// animation, and the binary data in metres.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "stimuli/model/gltf_export.h"
#include "tests/temp_dir.h"

namespace facestudy::model {
namespace {

namespace fs = std::filesystem;

uint32_t U32(const std::string& s, size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

// The accessor's floats, from the BIN chunk.
std::vector<float> Floats(const nlohmann::json& doc, const std::string& bin, int accessor) {
  const auto& a = doc["accessors"][accessor];
  const auto& v = doc["bufferViews"][a["bufferView"].get<int>()];
  const size_t per = a["type"] == "VEC3"   ? 3
                     : a["type"] == "VEC4" ? 4
                     : a["type"] == "VEC2" ? 2
                                           : 1;
  std::vector<float> out(a["count"].get<size_t>() * per);
  std::memcpy(out.data(), bin.data() + v["byteOffset"].get<size_t>(), out.size() * sizeof(float));
  return out;
}

TEST(GltfExport, AnAnimatedTriangleReadsBackInMetres) {
  TriangleMesh m;
  m.vertices.resize(3, 3);
  m.vertices << 0, 100, 0, 0, 0, 50, 0, 0, 0;  // mm: (0,0,0), (100,0,0), (0,50,0)
  m.faces.resize(3, 1);
  m.faces << 0, 1, 2;
  const Eigen::Matrix3Xf delta = Eigen::Matrix3Xf::Constant(3, 3, 10.0f);  // 10 mm
  GltfAnimation anim;
  anim.times_s = {0.0, 0.5};
  anim.weights.resize(1, 2);
  anim.weights << 0.0, 1.0;
  anim.head.assign(2, Eigen::Isometry3d::Identity());
  anim.head[1].translation() = Eigen::Vector3d(0, 20, 0);  // 20 mm up
  const fs::path path = test::TempPath("gltf.glb");
  WriteGlb(path, m, {"AU12"}, {delta}, anim, "", "test (A)");
  std::ifstream in(path, std::ios::binary);
  const std::string glb((std::istreambuf_iterator<char>(in)), {});
  fs::remove(path);

  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(U32(glb, 0), 0x46546C67u);  // "glTF"
  EXPECT_EQ(U32(glb, 4), 2u);
  EXPECT_EQ(U32(glb, 8), glb.size());
  const uint32_t json_len = U32(glb, 12);
  EXPECT_EQ(U32(glb, 16), 0x4E4F534Au);  // "JSON"
  EXPECT_EQ(json_len % 4, 0u);
  const auto doc = nlohmann::json::parse(glb.substr(20, json_len));
  const size_t bin_at = 20 + json_len;
  EXPECT_EQ(U32(glb, bin_at + 4), 0x004E4942u);  // "BIN\0"
  const std::string bin = glb.substr(bin_at + 8, U32(glb, bin_at));

  const auto& mesh = doc["meshes"][0];
  EXPECT_EQ(mesh["extras"]["targetNames"], nlohmann::json({"AU12"}));
  const auto& prim = mesh["primitives"][0];
  const std::vector<float> pos = Floats(doc, bin, prim["attributes"]["POSITION"]);
  EXPECT_FLOAT_EQ(pos[3], 0.1f);   // 100 mm
  EXPECT_FLOAT_EQ(pos[7], 0.05f);  // 50 mm
  EXPECT_EQ(doc["accessors"][prim["attributes"]["POSITION"].get<int>()]["max"][0], 0.1f);
  const std::vector<float> target = Floats(doc, bin, prim["targets"][0]["POSITION"]);
  EXPECT_FLOAT_EQ(target[0], 0.01f);
  const std::vector<float> normal = Floats(doc, bin, prim["attributes"]["NORMAL"]);
  EXPECT_FLOAT_EQ(normal[2], 1.0f);  // counter-clockwise in the xy plane: +z
  // The animation: weights 0 -> 1, the head 20 mm up (0.02 m) at 0.5 s.
  const auto& anim_json = doc["animations"][0];
  ASSERT_EQ(anim_json["channels"].size(), 3u);
  std::map<std::string, int> sampler;
  for (const auto& c : anim_json["channels"]) sampler[c["target"]["path"]] = c["sampler"];
  const auto& samplers = anim_json["samplers"];
  EXPECT_EQ(Floats(doc, bin, samplers[sampler["weights"]]["input"]), (std::vector<float>{0, 0.5f}));
  EXPECT_EQ(Floats(doc, bin, samplers[sampler["weights"]]["output"]), (std::vector<float>{0, 1}));
  const std::vector<float> t = Floats(doc, bin, samplers[sampler["translation"]]["output"]);
  EXPECT_FLOAT_EQ(t[4], 0.02f);
  const std::vector<float> r = Floats(doc, bin, samplers[sampler["rotation"]]["output"]);
  EXPECT_FLOAT_EQ(r[3], 1.0f);  // identity quaternion, w last
}

}  // namespace
}  // namespace facestudy::model
