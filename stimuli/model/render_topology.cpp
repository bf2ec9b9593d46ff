#include "stimuli/model/render_topology.h"

#include <map>

#include "stimuli/model/subdivision.h"

namespace facestudy::model {

namespace {

Eigen::Matrix3Xi KeptFaces(const TriangleMesh& mesh, const std::vector<bool>& keep) {
  std::vector<int> kept;
  for (int f = 0; f < mesh.face_count(); ++f)
    if (keep.empty() || keep[static_cast<size_t>(f)]) kept.push_back(f);
  Eigen::Matrix3Xi out(3, static_cast<Eigen::Index>(kept.size()));
  for (size_t i = 0; i < kept.size(); ++i)
    out.col(static_cast<Eigen::Index>(i)) = mesh.faces.col(kept[i]);
  return out;
}

}  // namespace

Eigen::Matrix3Xf RenderTopology::Normals(const Eigen::Matrix3Xf& positions,
                                         const Eigen::Matrix3Xf& mapped) const {
  if (subdivided) return VertexNormals(mapped, faces);
  Eigen::Matrix3Xf n = VertexNormals(positions, source_faces) * positions_t;
  return n.colwise().normalized();
}

RenderTopology SubdividedTopology(const TriangleMesh& mesh, const std::vector<bool>& keep_face) {
  RenderTopology t;
  const Eigen::Matrix3Xi faces = KeptFaces(mesh, keep_face);
  LoopSubdivision sub = MakeLoopSubdivision(faces, mesh.vertex_count());
  Eigen::Matrix2Xf uv = Eigen::Matrix2Xf::Constant(2, mesh.vertex_count(), 0.5f);
  if (mesh.uvs.cols() > 0)
    for (int f = 0; f < mesh.face_count(); ++f)
      for (int k = 0; k < 3; ++k)
        uv.col(mesh.faces(k, f)) = mesh.uvs.col(mesh.face_uvs(k, f)).cast<float>();
  t.uvs = uv * sub.uvs_t;
  t.positions_t = std::move(sub.positions_t);
  t.faces = std::move(sub.faces);
  t.subdivided = true;
  return t;
}

RenderTopology SeamSplitTopology(const TriangleMesh& mesh, const std::vector<bool>& keep_face) {
  RenderTopology t;
  const bool has_uv = mesh.uvs.cols() > 0 && mesh.face_uvs.cols() == mesh.faces.cols();
  std::map<std::pair<int, int>, int> split;  // (vertex, uv) -> drawn vertex
  std::vector<int> source;
  std::vector<Eigen::Vector2f> uvs;
  std::vector<Eigen::Vector3i> faces;
  for (int f = 0; f < mesh.face_count(); ++f) {
    if (!keep_face.empty() && !keep_face[static_cast<size_t>(f)]) continue;
    Eigen::Vector3i out;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces(k, f), u = has_uv ? mesh.face_uvs(k, f) : -1;
      auto [it, fresh] = split.emplace(std::make_pair(v, u), static_cast<int>(source.size()));
      if (fresh) {
        source.push_back(v);
        uvs.push_back(has_uv ? Eigen::Vector2f(mesh.uvs.col(u).cast<float>())
                             : Eigen::Vector2f(0.5f, 0.5f));
      }
      out[k] = it->second;
    }
    faces.push_back(out);
  }
  std::vector<Eigen::Triplet<float>> entries;
  for (size_t i = 0; i < source.size(); ++i)
    entries.emplace_back(source[i], static_cast<int>(i), 1.0f);
  t.positions_t.resize(mesh.vertex_count(), static_cast<Eigen::Index>(source.size()));
  t.positions_t.setFromTriplets(entries.begin(), entries.end());
  t.faces.resize(3, static_cast<Eigen::Index>(faces.size()));
  for (size_t i = 0; i < faces.size(); ++i) t.faces.col(static_cast<Eigen::Index>(i)) = faces[i];
  t.uvs.resize(2, static_cast<Eigen::Index>(uvs.size()));
  for (size_t i = 0; i < uvs.size(); ++i) t.uvs.col(static_cast<Eigen::Index>(i)) = uvs[i];
  t.source_faces = KeptFaces(mesh, keep_face);
  return t;
}

}  // namespace facestudy::model
