#include "stimuli/model/gltf_import.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <map>
#include <unordered_map>

#include "facestudy/common/ascii.h"
#include "facestudy/common/input_error.h"
#include "stimuli/model/gltf_document.h"

namespace facestudy::model {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const json& ArrayOf(const json& j, const char* key) {
  static const json empty = json::array();
  const auto it = j.is_object() ? j.find(key) : j.end();
  return it != j.end() && it->is_array() ? *it : empty;
}

// The first element of an array, or an empty object.
const json& First(const json& array) {
  static const json none = json::object();
  return array.empty() ? none : array[0];
}

// The node's local transform: `matrix` (column-major) or translation * rotation * scale.
Eigen::Affine3d LocalTransform(const json& node) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  const auto nums = [&](const char* key, size_t n) {
    std::vector<double> v;
    const json& a = ArrayOf(node, key);
    if (a.size() == n)
      for (const auto& x : a) v.push_back(x.get<double>());
    return v;
  };
  if (const auto m = nums("matrix", 16); !m.empty()) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) t.matrix()(r, c) = m[static_cast<size_t>(4 * c + r)];
    return t;
  }
  if (const auto tr = nums("translation", 3); !tr.empty())
    t.translate(Eigen::Vector3d(tr[0], tr[1], tr[2]));
  if (const auto q = nums("rotation", 4); !q.empty())
    t.rotate(Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized());
  if (const auto s = nums("scale", 3); !s.empty()) t.scale(Eigen::Vector3d(s[0], s[1], s[2]));
  return t;
}

// The world transform of the first node that uses mesh `mesh` (identity when none does).
Eigen::Affine3d MeshWorldTransform(const json& doc, int mesh) {
  const json& nodes = ArrayOf(doc, "nodes");
  std::vector<int> parent(nodes.size(), -1);
  for (size_t i = 0; i < nodes.size(); ++i)
    for (const auto& c : ArrayOf(nodes[i], "children"))
      if (c.is_number_unsigned() && c.get<size_t>() < nodes.size())
        parent[c.get<size_t>()] = static_cast<int>(i);
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (!nodes[i].is_object() || nodes[i].value("mesh", -1) != mesh) continue;
    Eigen::Affine3d world = Eigen::Affine3d::Identity();
    size_t depth = 0;
    for (int n = static_cast<int>(i); n >= 0 && depth <= nodes.size(); n = parent[n], ++depth)
      world = LocalTransform(nodes[static_cast<size_t>(n)]) * world;
    return world;
  }
  return Eigen::Affine3d::Identity();
}

std::vector<std::string> TargetNames(const GltfDocument& d, const json& mesh, size_t targets) {
  std::vector<std::string> names;
  for (const json* holder : {&mesh, &First(ArrayOf(mesh, "primitives"))}) {
    if (!holder->is_object() || !holder->contains("extras")) continue;
    const json& n = ArrayOf((*holder)["extras"], "targetNames");
    if (n.empty()) continue;
    if (n.size() != targets)
      d.Fail("extras.targetNames",
             std::to_string(n.size()) + " names for " + std::to_string(targets) + " morph targets");
    for (const auto& s : n) names.push_back(s.is_string() ? s.get<std::string>() : "");
    return names;
  }
  d.Fail("meshes", "its " + std::to_string(targets) +
                       " morph targets have no names (mesh.extras.targetNames)");
}

// The mesh with the most morph targets.
int PickMesh(const GltfDocument& d, std::vector<std::string>* warnings) {
  const json& meshes = ArrayOf(d.doc(), "meshes");
  int best = -1;
  size_t best_n = 0, with_targets = 0;
  for (size_t i = 0; i < meshes.size(); ++i) {
    const size_t n = ArrayOf(First(ArrayOf(meshes[i], "primitives")), "targets").size();
    if (n > 0) ++with_targets;
    if (n > best_n) best = static_cast<int>(i), best_n = n;
  }
  if (best < 0)
    d.Fail("meshes", meshes.empty() ? "the file has no mesh" : "no mesh has morph targets");
  if (with_targets > 1 && warnings)
    warnings->push_back(d.source() + ": " + std::to_string(with_targets) +
                        " meshes have morph targets; mesh " + std::to_string(best) +
                        " (the one with most) is read");
  return best;
}

struct Joined {                         // all primitives of the mesh, vertices not yet welded
  std::vector<float> pos, uv;           // V x 3, V x 2
  std::vector<std::vector<float>> tgt;  // per target, V x 3
  std::vector<uint32_t> corners;        // F x 3
  std::vector<int> face_parts;
  std::vector<std::string> part_names;
  bool has_uv = true;
  int material = -1;
  // Vertex blocks read so far (first vertex, count), by their accessors (POSITION,
  // TEXCOORD_0, the targets' POSITION).
  std::map<std::vector<int>, std::pair<size_t, size_t>> blocks;
};

// The vertex block of a primitive (positions, UVs, deltas) appended to `j`; returns its
// first vertex and count. Primitives that share their accessors (one per material, as
// facestudy writes them) share one block.
std::pair<size_t, size_t> VertexBlock(const GltfDocument& d, const json& prim,
                                      const std::string& place, size_t targets, Joined& j) {
  const json& attributes = prim.value("attributes", json::object());
  const int pa = d.IndexAt(attributes, "POSITION", UINT32_MAX, -1, place);
  if (pa < 0) d.Fail(place, "has no POSITION");
  const int ua = d.IndexAt(attributes, "TEXCOORD_0", UINT32_MAX, -1, place);
  const json& tl = ArrayOf(prim, "targets");
  if (tl.size() != targets)
    d.Fail(place, std::to_string(tl.size()) + " morph targets, the first primitive has " +
                      std::to_string(targets));
  std::vector<int> key{pa, ua};
  for (size_t t = 0; t < targets; ++t)
    key.push_back(d.IndexAt(tl[t], "POSITION", UINT32_MAX, -1, place));
  if (const auto it = j.blocks.find(key); it != j.blocks.end()) return it->second;
  const std::vector<float> pos = d.Floats(pa, 3, place + " POSITION");
  const size_t nv = pos.size() / 3, base = j.pos.size() / 3;
  for (size_t t = 0; t < targets; ++t) {
    const std::string tp = place + " targets[" + std::to_string(t) + "]";
    std::vector<float> delta(3 * nv, 0.0f);
    if (key[2 + t] >= 0) delta = d.Floats(key[2 + t], 3, tp + " POSITION");
    if (delta.size() != pos.size())
      d.Fail(tp, std::to_string(delta.size() / 3) + " vertices, but the primitive has " +
                     std::to_string(nv));
    j.tgt[t].insert(j.tgt[t].end(), delta.begin(), delta.end());
  }
  std::vector<float> uv(2 * nv, 0.5f);
  if (ua >= 0) uv = d.Floats(ua, 2, place + " TEXCOORD_0");
  if (ua < 0) j.has_uv = false;
  if (uv.size() != 2 * nv) d.Fail(place, "TEXCOORD_0 and POSITION differ in count");
  for (size_t i = 0; i < nv; ++i) uv[2 * i + 1] = 1.0f - uv[2 * i + 1];  // glTF v runs down
  j.pos.insert(j.pos.end(), pos.begin(), pos.end());
  j.uv.insert(j.uv.end(), uv.begin(), uv.end());
  return j.blocks[key] = {base, nv};
}

void AddPrimitive(const GltfDocument& d, const json& prim, size_t k, size_t targets, Joined& j) {
  const std::string place = "primitives[" + std::to_string(k) + "]";
  if (prim.value("mode", 4) != 4) d.Fail(place, "is not a triangle list (mode 4)");
  const auto [base, nv] = VertexBlock(d, prim, place, targets, j);
  std::vector<uint32_t> idx;
  const int ia = d.IndexAt(prim, "indices", UINT32_MAX, -1, place);
  if (ia >= 0) {
    idx = d.Indices(ia, place + " indices");
  } else {
    for (size_t i = 0; i < nv; ++i) idx.push_back(static_cast<uint32_t>(i));
  }
  if (idx.size() % 3) d.Fail(place, "an index count that is not a multiple of 3");
  for (uint32_t i : idx)
    if (i >= nv) d.Fail(place, "an index past the primitive's " + std::to_string(nv) + " vertices");
  const int material = d.IndexAt(prim, "material", UINT32_MAX, -1, place);
  if (j.material < 0) j.material = material;
  const json& mats = ArrayOf(d.doc(), "materials");
  std::string part = "primitive" + std::to_string(k);
  if (material >= 0 && static_cast<size_t>(material) < mats.size() && mats[material].is_object())
    part = mats[material].value("name", part);
  j.part_names.push_back(part);
  for (size_t i = 0; i < idx.size(); ++i) j.corners.push_back(static_cast<uint32_t>(base + idx[i]));
  j.face_parts.insert(j.face_parts.end(), idx.size() / 3, static_cast<int>(k));
}

// One vertex per distinct (position, deltas); returns the welded index of each vertex.
std::vector<int> Weld(const Joined& j, int* welded_count) {
  const size_t nv = j.pos.size() / 3;
  const auto key = [&](size_t i) {
    std::vector<float> k(j.pos.begin() + 3 * i, j.pos.begin() + 3 * i + 3);
    for (const auto& t : j.tgt) k.insert(k.end(), t.begin() + 3 * i, t.begin() + 3 * i + 3);
    return k;
  };
  std::unordered_map<size_t, std::vector<size_t>> by_hash;
  std::vector<int> map(nv);
  int next = 0;
  for (size_t i = 0; i < nv; ++i) {
    const std::vector<float> k = key(i);
    size_t h = 1469598103934665603ull;
    for (float f : k) {
      uint32_t b;
      std::memcpy(&b, &f, 4);
      h = (h ^ b) * 1099511628211ull;
    }
    auto& bucket = by_hash[h];
    int found = -1;
    for (size_t other : bucket)
      if (key(other) == k) found = map[other];
    if (found < 0) found = next++, bucket.push_back(i);
    map[i] = found;
  }
  *welded_count = next;
  return map;
}

std::string TexturePng(const GltfDocument& d, int material, std::vector<std::string>* warnings) {
  const json& mats = ArrayOf(d.doc(), "materials");
  if (material < 0 || static_cast<size_t>(material) >= mats.size()) return {};
  const json pbr = mats[material].value("pbrMetallicRoughness", json::object());
  const int tex = d.IndexAt(pbr.value("baseColorTexture", json::object()), "index", UINT32_MAX, -1,
                            "materials");
  const json& textures = ArrayOf(d.doc(), "textures");
  if (tex < 0 || static_cast<size_t>(tex) >= textures.size()) return {};
  const int image = d.IndexAt(textures[tex], "source", UINT32_MAX, -1, "textures");
  if (image < 0) return {};
  std::string bytes = d.ImageBytes(image);
  if (bytes.rfind("\x89PNG", 0) != 0) {
    if (warnings)
      warnings->push_back(d.source() + ": the base colour image is not a PNG; the face is " +
                          "drawn in a plain skin tone");
    return {};
  }
  return bytes;
}

GltfMorphMesh Import(const GltfDocument& d) {
  std::vector<std::string> warnings;
  const int mi = PickMesh(d, &warnings);
  const json& mesh = ArrayOf(d.doc(), "meshes")[static_cast<size_t>(mi)];
  const json& prims = ArrayOf(mesh, "primitives");
  const size_t targets = ArrayOf(First(prims), "targets").size();
  Joined j;
  j.tgt.resize(targets);
  for (size_t k = 0; k < prims.size(); ++k) AddPrimitive(d, prims[k], k, targets, j);
  GltfMorphMesh out;
  out.target_names = TargetNames(d, mesh, targets);
  int nw = 0;
  const std::vector<int> weld = Weld(j, &nw);
  const Eigen::Affine3d world = MeshWorldTransform(d.doc(), mi);
  const size_t nv = j.pos.size() / 3, nf = j.corners.size() / 3;
  TriangleMesh& m = out.neutral;
  m.vertices.resize(3, nw);
  out.deltas.assign(targets, Eigen::Matrix3Xd(3, nw));
  for (size_t i = 0; i < nv; ++i) {
    const Eigen::Vector3d p(j.pos[3 * i], j.pos[3 * i + 1], j.pos[3 * i + 2]);
    m.vertices.col(weld[i]) = world * p;
    for (size_t t = 0; t < targets; ++t)
      out.deltas[t].col(weld[i]) =
          world.linear() *
          Eigen::Vector3d(j.tgt[t][3 * i], j.tgt[t][3 * i + 1], j.tgt[t][3 * i + 2]);
  }
  if (nf == 0) d.Fail("meshes[" + std::to_string(mi) + "]", "has no triangles");
  m.faces.resize(3, static_cast<Eigen::Index>(nf));
  for (size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) m.faces(k, f) = weld[j.corners[3 * f + k]];
  if (world.linear().determinant() < 0) m.faces.row(1).swap(m.faces.row(2));  // mirrored
  if (j.has_uv) {
    m.uvs = Eigen::Map<const Eigen::Matrix2Xf>(j.uv.data(), 2, static_cast<Eigen::Index>(nv))
                .cast<double>();
    m.face_uvs.resize(3, static_cast<Eigen::Index>(nf));
    for (size_t f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) m.face_uvs(k, f) = static_cast<int>(j.corners[3 * f + k]);
    if (world.linear().determinant() < 0) m.face_uvs.row(1).swap(m.face_uvs.row(2));
  }
  m.part_names = j.part_names;
  m.face_parts = j.face_parts;
  out.texture_png = TexturePng(d, j.material, &warnings);
  out.warnings = std::move(warnings);
  return out;
}

}  // namespace

bool IsGltfPath(const fs::path& path) {
  const std::string ext = LowerExtension(path);
  return ext == ".glb" || ext == ".gltf";
}

GltfMorphMesh ReadGltfMorphMesh(const fs::path& path) {
  if (!fs::is_regular_file(path)) throw InputError(path.string(), 0, "is not a file");
  try {
    const GltfDocument d = GltfDocument::Read(path);
    return Import(d);
  } catch (const json::exception& e) {  // a value of the wrong JSON type
    throw InputError(path.string(), 0, std::string("malformed glTF: ") + e.what());
  }
}

}  // namespace facestudy::model
