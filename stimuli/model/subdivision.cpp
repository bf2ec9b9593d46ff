#include "stimuli/model/subdivision.h"

#include <cmath>
#include <map>
#include <vector>

namespace facestudy::model {

LoopSubdivision MakeLoopSubdivision(const Eigen::Matrix3Xi& faces, int nv) {
  struct Edge {
    int index = -1, faces = 0, opposite[2] = {-1, -1};
  };
  std::map<std::pair<int, int>, Edge> edges;
  for (Eigen::Index f = 0; f < faces.cols(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = faces(k, f), b = faces((k + 1) % 3, f), c = faces((k + 2) % 3, f);
      Edge& e = edges[{std::min(a, b), std::max(a, b)}];
      if (e.faces < 2) e.opposite[e.faces] = c;
      ++e.faces;
    }
  int next = nv;
  for (auto& [key, e] : edges) e.index = next++;
  std::vector<std::vector<int>> neighbours(nv), boundary(nv);
  for (const auto& [key, e] : edges) {
    neighbours[key.first].push_back(key.second), neighbours[key.second].push_back(key.first);
    if (e.faces == 1)
      boundary[key.first].push_back(key.second), boundary[key.second].push_back(key.first);
  }
  std::vector<Eigen::Triplet<float>> s, u;
  for (int v = 0; v < nv; ++v) {
    u.emplace_back(v, v, 1.0f);
    if (!boundary[v].empty()) {
      if (boundary[v].size() == 2) {
        s.emplace_back(v, v, 0.75f);
        s.emplace_back(v, boundary[v][0], 0.125f);
        s.emplace_back(v, boundary[v][1], 0.125f);
      } else {
        s.emplace_back(v, v, 1.0f);  // a corner or non-manifold vertex stays put
      }
      continue;
    }
    const double n = static_cast<double>(neighbours[v].size());
    if (n == 0) {
      s.emplace_back(v, v, 1.0f);
      continue;
    }
    const double c = 3.0 / 8.0 + 0.25 * std::cos(2 * M_PI / n);
    const double beta = (5.0 / 8.0 - c * c) / n;
    s.emplace_back(v, v, static_cast<float>(1 - n * beta));
    for (int w : neighbours[v]) s.emplace_back(v, w, static_cast<float>(beta));
  }
  for (const auto& [key, e] : edges) {
    u.emplace_back(e.index, key.first, 0.5f), u.emplace_back(e.index, key.second, 0.5f);
    if (e.faces == 2) {
      s.emplace_back(e.index, key.first, 0.375f), s.emplace_back(e.index, key.second, 0.375f);
      s.emplace_back(e.index, e.opposite[0], 0.125f),
          s.emplace_back(e.index, e.opposite[1], 0.125f);
    } else {
      s.emplace_back(e.index, key.first, 0.5f), s.emplace_back(e.index, key.second, 0.5f);
    }
  }
  LoopSubdivision out;
  out.vertex_count = next;
  Eigen::SparseMatrix<float> S(next, nv), U(next, nv);
  S.setFromTriplets(s.begin(), s.end());
  U.setFromTriplets(u.begin(), u.end());
  out.positions_t = S.transpose();
  out.uvs_t = U.transpose();
  out.faces.resize(3, faces.cols() * 4);
  auto mid = [&](int a, int b) { return edges.at({std::min(a, b), std::max(a, b)}).index; };
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    const int a = faces(0, f), b = faces(1, f), c = faces(2, f);
    const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    out.faces.col(4 * f) = Eigen::Vector3i(a, ab, ca);
    out.faces.col(4 * f + 1) = Eigen::Vector3i(ab, b, bc);
    out.faces.col(4 * f + 2) = Eigen::Vector3i(ca, bc, c);
    out.faces.col(4 * f + 3) = Eigen::Vector3i(ab, bc, ca);
  }
  return out;
}

}  // namespace facestudy::model
