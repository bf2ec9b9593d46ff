#include "stimuli/model/gltf_export.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "facestudy/common/atomic_output.h"

namespace facestudy::model {

namespace {
using nlohmann::json;

constexpr int kFloat = 5126, kUint = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

class Builder {
 public:
  // Appends raw floats as a bufferView + accessor; returns the accessor index.
  int Floats(const std::vector<float>& data, int components, const char* type, bool minmax,
             int target = 0) {
    const size_t count = data.size() / static_cast<size_t>(components);
    const int view = View(data.data(), data.size() * sizeof(float), target);
    json acc = {{"bufferView", view}, {"componentType", kFloat}, {"count", count}, {"type", type}};
    if (minmax) {
      std::vector<float> lo(components, 1e30f), hi(components, -1e30f);
      for (size_t i = 0; i < count; ++i)
        for (int c = 0; c < components; ++c) {
          lo[c] = std::min(lo[c], data[i * components + c]);
          hi[c] = std::max(hi[c], data[i * components + c]);
        }
      acc["min"] = lo, acc["max"] = hi;
    }
    accessors.push_back(acc);
    return static_cast<int>(accessors.size()) - 1;
  }
  int Indices(const std::vector<uint32_t>& data) {
    const int view = View(data.data(), data.size() * sizeof(uint32_t), kElementArrayBuffer);
    accessors.push_back({{"bufferView", view},
                         {"componentType", kUint},
                         {"count", data.size()},
                         {"type", "SCALAR"}});
    return static_cast<int>(accessors.size()) - 1;
  }
  int Bytes(const std::string& bytes) { return View(bytes.data(), bytes.size(), 0); }
  std::string bin;
  json views = json::array(), accessors = json::array();

 private:
  int View(const void* p, size_t n, int target) {
    while (bin.size() % 4) bin.push_back('\0');
    json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", n}};
    if (target) v["target"] = target;
    bin.append(static_cast<const char*>(p), n);
    views.push_back(v);
    return static_cast<int>(views.size()) - 1;
  }
};

void Put32(std::string& s, uint32_t v) {
  s.append(reinterpret_cast<const char*>(&v), 4);
}
constexpr float kMetre = 0.001f;  // mm -> m

// glTF vertices: one per (mesh vertex, UV index) pair, so that a vertex on a UV seam is
// split as glTF needs (its attributes are per vertex). Returns, per glTF vertex, the mesh
// vertex and the UV index (-1 without UVs), and fills the glTF corner indices (F x 3).
std::vector<std::pair<int, int>> SplitAtSeams(const TriangleMesh& m, std::vector<uint32_t>* idx) {
  std::map<std::pair<int, int>, uint32_t> index;
  std::vector<std::pair<int, int>> verts;
  const bool has_uv = m.uvs.cols() > 0;
  for (int f = 0; f < m.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::pair<int, int> key{m.faces(k, f), has_uv ? m.face_uvs(k, f) : -1};
      const auto [it, added] = index.emplace(key, static_cast<uint32_t>(verts.size()));
      if (added) verts.push_back(key);
      idx->push_back(it->second);
    }
  return verts;
}

// The primitives: one per part of `m` (its OBJ groups; one in all when it has none), each
// with its own triangles and its material (numbered as the parts), all sharing the vertex
// attributes (positions in m, normals smooth across seams, UVs) and the morph targets.
json Primitives(Builder& b, const TriangleMesh& m, const std::vector<Eigen::Matrix3Xf>& deltas) {
  std::vector<uint32_t> idx;
  const std::vector<std::pair<int, int>> verts = SplitAtSeams(m, &idx);
  const Eigen::Matrix3Xf normals = VertexNormals(m.vertices.cast<float>(), m.faces);
  const size_t nv = verts.size();
  std::vector<float> pos(3 * nv), nrm(3 * nv), uv(2 * nv, 0.5f);
  for (size_t i = 0; i < nv; ++i) {
    const auto [v, t] = verts[i];
    for (int k = 0; k < 3; ++k) {
      pos[3 * i + k] = static_cast<float>(m.vertices(k, v)) * kMetre;
      nrm[3 * i + k] = normals(k, v);
    }
    if (t >= 0) {
      uv[2 * i] = static_cast<float>(m.uvs(0, t));
      uv[2 * i + 1] = 1.0f - static_cast<float>(m.uvs(1, t));  // glTF v runs down
    }
  }
  const json attributes = {{"POSITION", b.Floats(pos, 3, "VEC3", true, kArrayBuffer)},
                           {"NORMAL", b.Floats(nrm, 3, "VEC3", false, kArrayBuffer)},
                           {"TEXCOORD_0", b.Floats(uv, 2, "VEC2", false, kArrayBuffer)}};
  json targets = json::array();
  for (const auto& d : deltas) {
    std::vector<float> t(3 * nv);
    for (size_t i = 0; i < nv; ++i)
      for (int k = 0; k < 3; ++k) t[3 * i + k] = d(k, verts[i].first) * kMetre;
    targets.push_back({{"POSITION", b.Floats(t, 3, "VEC3", true, kArrayBuffer)}});
  }
  const size_t parts = std::max<size_t>(1, m.part_names.size());
  json prims = json::array();
  for (size_t part = 0; part < parts; ++part) {
    std::vector<uint32_t> part_idx;
    for (int f = 0; f < m.face_count(); ++f)
      if (m.part_names.empty() || m.face_parts[static_cast<size_t>(f)] == static_cast<int>(part))
        part_idx.insert(part_idx.end(), idx.begin() + 3 * f, idx.begin() + 3 * f + 3);
    if (part_idx.empty()) continue;
    json prim = {{"attributes", attributes},
                 {"indices", b.Indices(part_idx)},
                 {"mode", 4},
                 {"material", part}};
    if (!targets.empty()) prim["targets"] = targets;
    prims.push_back(prim);
  }
  return prims;
}

// The skin material, with the texture (PNG bytes, may be empty) as its base colour; one
// copy per part, named as the part, so that a reader gets the parts back.
void AddMaterials(json& doc, Builder& b, const std::string& texture_png,
                  const std::vector<std::string>& parts) {
  json material = {{"name", "skin"},
                   {"alphaMode", "BLEND"},
                   {"doubleSided", true},
                   {"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.7}}}};
  if (!texture_png.empty()) {
    const int view = b.Bytes(texture_png);
    doc["images"] = {{{"bufferView", view}, {"mimeType", "image/png"}}};
    doc["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9987}}};
    doc["textures"] = {{{"sampler", 0}, {"source", 0}}};
    material["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  }
  doc["materials"] = json::array();
  for (const std::string& part : parts.empty() ? std::vector<std::string>{"skin"} : parts) {
    material["name"] = part;
    doc["materials"].push_back(material);
  }
}

// The weights and head animations of the mesh node.
void AddAnimation(json& doc, Builder& b, const GltfAnimation& anim, const std::string& name) {
  const size_t n = anim.times_s.size();
  if (n > 0) {
    std::vector<float> times(n);
    for (size_t i = 0; i < n; ++i) times[i] = static_cast<float>(anim.times_s[i]);
    const int input = b.Floats(times, 1, "SCALAR", true);
    json samplers = json::array(), channels = json::array();
    if (anim.weights.rows() > 0) {
      std::vector<float> w;
      for (size_t i = 0; i < n; ++i)
        for (Eigen::Index k = 0; k < anim.weights.rows(); ++k)
          w.push_back(static_cast<float>(anim.weights(k, static_cast<Eigen::Index>(i))));
      samplers.push_back({{"input", input},
                          {"output", b.Floats(w, 1, "SCALAR", false)},
                          {"interpolation", "LINEAR"}});
      channels.push_back({{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}});
    }
    if (anim.head.size() == n) {
      std::vector<float> t, r;
      for (const auto& h : anim.head) {
        const Eigen::Vector3d tr = h.translation() * kMetre;
        Eigen::Quaterniond q(h.linear());
        q.normalize();
        t.insert(t.end(), {static_cast<float>(tr.x()), static_cast<float>(tr.y()),
                           static_cast<float>(tr.z())});
        r.insert(r.end(), {static_cast<float>(q.x()), static_cast<float>(q.y()),
                           static_cast<float>(q.z()), static_cast<float>(q.w())});
      }
      samplers.push_back({{"input", input},
                          {"output", b.Floats(t, 3, "VEC3", false)},
                          {"interpolation", "LINEAR"}});
      channels.push_back({{"sampler", static_cast<int>(samplers.size()) - 1},
                          {"target", {{"node", 0}, {"path", "translation"}}}});
      samplers.push_back({{"input", input},
                          {"output", b.Floats(r, 4, "VEC4", false)},
                          {"interpolation", "LINEAR"}});
      channels.push_back({{"sampler", static_cast<int>(samplers.size()) - 1},
                          {"target", {{"node", 0}, {"path", "rotation"}}}});
    }
    doc["animations"] = {{{"name", name}, {"samplers", samplers}, {"channels", channels}}};
  }
}

// The GLB container: header, JSON chunk and BIN chunk, each padded to 4 bytes.
std::string Container(json& doc, Builder& b) {
  while (b.bin.size() % 4) b.bin.push_back('\0');
  doc["buffers"] = {{{"byteLength", b.bin.size()}}};
  doc["bufferViews"] = b.views;
  doc["accessors"] = b.accessors;
  std::string js = doc.dump();
  while (js.size() % 4) js.push_back(' ');
  std::string glb;
  Put32(glb, 0x46546C67);  // "glTF"
  Put32(glb, 2);
  Put32(glb, static_cast<uint32_t>(12 + 8 + js.size() + 8 + b.bin.size()));
  Put32(glb, static_cast<uint32_t>(js.size()));
  Put32(glb, 0x4E4F534A);  // "JSON"
  glb += js;
  Put32(glb, static_cast<uint32_t>(b.bin.size()));
  Put32(glb, 0x004E4942);  // "BIN\0"
  glb += b.bin;
  return glb;
}

}  // namespace

void WriteGlb(const std::filesystem::path& path, const TriangleMesh& m,
              const std::vector<std::string>& names, const std::vector<Eigen::Matrix3Xf>& deltas,
              const GltfAnimation& anim, const std::string& texture_png, const std::string& name) {
  Builder b;
  json mesh = {{"name", name},
               {"primitives", Primitives(b, m, deltas)},
               {"extras", {{"targetNames", names}}}};
  mesh["weights"] = std::vector<float>(deltas.size(), 0.0f);
  json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", "facestudy"}};
  doc["scene"] = 0;
  doc["scenes"] = {{{"nodes", {0}}}};
  doc["nodes"] = {{{"name", name}, {"mesh", 0}}};
  doc["meshes"] = {mesh};
  AddMaterials(doc, b, texture_png, m.part_names);
  AddAnimation(doc, b, anim, name);
  WriteFileAtomically(path, Container(doc, b));
}

}  // namespace facestudy::model
