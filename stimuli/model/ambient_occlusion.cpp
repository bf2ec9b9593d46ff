#include "stimuli/model/ambient_occlusion.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace facestudy::model {

namespace {

struct Grid {
  Eigen::Vector3f origin;
  float step;
  int nx, ny, nz;
  std::vector<uint8_t> cells;
  bool Solid(const Eigen::Vector3f& p) const {
    const Eigen::Vector3f q = (p - origin) / step;
    const int x = static_cast<int>(q.x()), y = static_cast<int>(q.y()), z = static_cast<int>(q.z());
    if (q.x() < 0 || q.y() < 0 || q.z() < 0 || x >= nx || y >= ny || z >= nz) return false;
    return cells[(static_cast<size_t>(z) * ny + y) * nx + x] != 0;
  }
  void Mark(const Eigen::Vector3f& p) {
    const Eigen::Vector3f q = (p - origin) / step;
    const int x = std::clamp(static_cast<int>(q.x()), 0, nx - 1);
    const int y = std::clamp(static_cast<int>(q.y()), 0, ny - 1);
    const int z = std::clamp(static_cast<int>(q.z()), 0, nz - 1);
    cells[(static_cast<size_t>(z) * ny + y) * nx + x] = 1;
  }
};

// Marks every voxel a triangle passes through, by sampling it at under half a voxel.
Grid Voxelise(const Eigen::Matrix3Xf& v, const Eigen::Matrix3Xi& f, float step) {
  Grid g;
  const Eigen::Vector3f lo = v.rowwise().minCoeff().array() - 2 * step;
  const Eigen::Vector3f hi = v.rowwise().maxCoeff().array() + 2 * step;
  g.origin = lo, g.step = step;
  g.nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / step));
  g.ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / step));
  g.nz = static_cast<int>(std::ceil((hi.z() - lo.z()) / step));
  g.cells.assign(static_cast<size_t>(g.nx) * g.ny * g.nz, 0);
  for (Eigen::Index t = 0; t < f.cols(); ++t) {
    const Eigen::Vector3f a = v.col(f(0, t)), b = v.col(f(1, t)), c = v.col(f(2, t));
    const float longest = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(2.0f * longest / step)));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const float u = float(i) / n, w = float(j) / n;
        g.Mark(a + u * (b - a) + w * (c - a));
      }
  }
  return g;
}

// Cosine-weighted directions around +z (a Fibonacci spiral on the disc, lifted).
std::vector<Eigen::Vector3f> HemisphereDirections(int n) {
  std::vector<Eigen::Vector3f> d;
  const float golden = static_cast<float>(M_PI * (3.0 - std::sqrt(5.0)));
  for (int i = 0; i < n; ++i) {
    const float r = std::sqrt((i + 0.5f) / n), phi = golden * i;
    d.emplace_back(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1 - r * r)));
  }
  return d;
}

}  // namespace

Eigen::VectorXf VertexAmbientOcclusion(const Eigen::Matrix3Xf& v, const Eigen::Matrix3Xi& f,
                                       const Eigen::Matrix3Xf& normals,
                                       const AmbientOcclusionOptions& o) {
  const float step = static_cast<float>(o.voxel_mm);
  const Grid g = Voxelise(v, f, step);
  const auto dirs = HemisphereDirections(o.rays);
  const int steps = static_cast<int>(o.reach_mm / step);
  Eigen::VectorXf ao(v.cols());
  for (Eigen::Index i = 0; i < v.cols(); ++i) {
    const Eigen::Vector3f n = normals.col(i);
    // A frame around the normal.
    const Eigen::Vector3f t =
        (std::abs(n.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY())
            .cross(n)
            .normalized();
    const Eigen::Vector3f b = n.cross(t);
    // Start two voxels out, so the vertex's own surface is not a hit.
    const Eigen::Vector3f start = v.col(i) + 2.0f * step * n;
    int open = 0;
    for (const auto& d : dirs) {
      const Eigen::Vector3f dir = d.x() * t + d.y() * b + d.z() * n;
      bool hit = false;
      for (int s = 0; s < steps && !hit; ++s) hit = g.Solid(start + (s * step) * dir);
      open += !hit;
    }
    ao[i] = static_cast<float>(open) / static_cast<float>(dirs.size());
  }
  return ao;
}

}  // namespace facestudy::model
