#include "stimuli/actors/scan_actor.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cmath>

#include "facestudy/common/random.h"
#include "stimuli/actors/action_units.h"

namespace facestudy::actors {

namespace {
constexpr int kColumns = 64, kRows = 62;

void AppendBytes(void* ctx, void* data, int size) {
  static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), static_cast<size_t>(size));
}

double Smooth(double e0, double e1, double x) {
  const double u = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

// Procedural skin: a warm base colour, low-frequency blotches, brows, lips, lid creases
// and lash lines; alpha falls to 0 over the outer 8 % of the mesh (the transparency map).
std::string SkinTexture(uint64_t seed) {
  constexpr int kSize = 512;
  Random rng(seed);
  // A few random low-frequency waves for the blotches.
  struct Wave {
    double fx, fy, phase, amp;
  };
  std::vector<Wave> waves;
  for (int i = 0; i < 12; ++i)
    waves.push_back(
        {rng.Uniform(2, 14), rng.Uniform(2, 14), rng.Uniform(0, 6.28), rng.Uniform(0.005, 0.02)});
  std::vector<unsigned char> px(static_cast<size_t>(kSize) * kSize * 4);
  for (int j = 0; j < kSize; ++j) {
    for (int i = 0; i < kSize; ++i) {
      const double u = (i + 0.5) / kSize, v = 1.0 - (j + 0.5) / kSize;  // PNG rows top-down
      const double s = 2 * u - 1, t = 2 * v - 1, as = std::abs(s);
      double r = 0.84, g = 0.66, b = 0.56;
      double n = 0;
      for (const auto& w : waves)
        n += w.amp * std::sin(w.fx * u * 6.28 + w.fy * v * 6.28 + w.phase);
      r += n, g += 0.8 * n, b += 0.7 * n;
      // Cheek flush, lips, brows, lid crease and lash line.
      const double flush =
          std::exp(-std::pow((as - 0.45) / 0.14, 2) - std::pow((t + 0.1) / 0.12, 2));
      r += 0.04 * flush, g -= 0.02 * flush;
      const double lips = std::exp(-std::pow(s / 0.27, 6) - std::pow((t - kMouthT) / 0.07, 2));
      r -= 0.08 * lips, g -= 0.22 * lips, b -= 0.14 * lips;
      const double brow = std::exp(-std::pow((as - 0.33) / 0.2, 4) -
                                   std::pow((t - 0.46 + 0.08 * std::pow(as - 0.3, 2)) / 0.03, 2));
      r -= 0.45 * brow, g -= 0.38 * brow, b -= 0.32 * brow;
      const double lash =
          std::exp(-std::pow((as - kEyeS) / 0.1, 4) - std::pow((t - kEyeT + 0.005) / 0.008, 2));
      r -= 0.5 * lash, g -= 0.45 * lash, b -= 0.4 * lash;
      const double crease =
          std::exp(-std::pow((as - kEyeS) / 0.11, 4) - std::pow((t - kEyeT - 0.06) / 0.012, 2));
      r -= 0.08 * crease, g -= 0.08 * crease, b -= 0.06 * crease;
      // An oval mask: the grid's corners fade out, so the face has no square outline.
      const double edge = std::sqrt(s * s + 0.85 * t * t);
      const double alpha = 1.0 - Smooth(0.86, 0.99, edge);
      unsigned char* p = &px[(static_cast<size_t>(j) * kSize + i) * 4];
      p[0] = static_cast<unsigned char>(std::clamp(r, 0.0, 1.0) * 255 + 0.5);
      p[1] = static_cast<unsigned char>(std::clamp(g, 0.0, 1.0) * 255 + 0.5);
      p[2] = static_cast<unsigned char>(std::clamp(b, 0.0, 1.0) * 255 + 0.5);
      p[3] = static_cast<unsigned char>(alpha * 255 + 0.5);
    }
  }
  std::string png;
  stbi_write_png_to_func(AppendBytes, &png, kSize, kSize, 4, px.data(), kSize * 4);
  return png;
}
}  // namespace

std::vector<std::string> ScanActorLabels() {
  std::vector<std::string> l = {"AU01", "AU02", "AU04", "AU05", "AU06", "AU07", "AU09",
                                "AU10", "AU12", "AU14", "AU15", "AU16", "AU17", "AU20",
                                "AU23", "AU24", "AU25", "AU26", "AU27", "AU45"};
  for (const char* s : {"AU02", "AU06", "AU07", "AU10", "AU12", "AU14", "AU15", "AU20", "AU45"}) {
    l.push_back(std::string(s) + "L");
    l.push_back(std::string(s) + "R");
  }
  std::sort(l.begin(), l.end());
  return l;
}

ScanActor MakeScanActor(uint64_t seed) {
  ScanActor a;
  a.identity = Identity{};  // the reference proportions
  // Grid over (s, t); the row nearest the mouth line is split into an upper and a
  // lower copy between the mouth corners so the lips can part.
  std::vector<double> ts(kRows), ss(kColumns);
  for (int r = 0; r < kRows; ++r) ts[r] = -1.0 + 2.0 * r / (kRows - 1);
  for (int c = 0; c < kColumns; ++c) ss[c] = -1.0 + 2.0 * c / (kColumns - 1);
  int mouth_row = 0;
  for (int r = 0; r < kRows; ++r)
    if (std::abs(ts[r] - kMouthT) < std::abs(ts[mouth_row] - kMouthT)) mouth_row = r;
  const double row_shift = kMouthT - ts[mouth_row];

  struct Vert {
    double s, t, upper;
  };
  std::vector<Vert> verts;
  std::vector<int> upper_index(static_cast<size_t>(kRows * kColumns)),
      lower_index(upper_index.size());
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kColumns; ++c) {
      // Rows near the mouth are nudged so the parting line lies exactly on kMouthT.
      const double t = ts[r] + row_shift * std::exp(-std::pow((r - mouth_row) / 1.5, 2));
      const double s = ss[c];
      const int k = r * kColumns + c;
      const bool split = r == mouth_row && std::abs(s) < kMouthHalfWidth - 1e-9;
      if (split) {
        upper_index[k] = static_cast<int>(verts.size());
        verts.push_back({s, t, 1.0});
        lower_index[k] = static_cast<int>(verts.size());
        verts.push_back({s, t, 0.0});
      } else {
        upper_index[k] = lower_index[k] = static_cast<int>(verts.size());
        verts.push_back({s, t, UpperLipWeight(s, t)});
      }
    }
  }
  auto& mesh = a.model.neutral;
  mesh.vertices.resize(3, static_cast<Eigen::Index>(verts.size()));
  mesh.uvs.resize(2, static_cast<Eigen::Index>(verts.size()));
  for (size_t i = 0; i < verts.size(); ++i) {
    mesh.vertices.col(static_cast<Eigen::Index>(i)) = FacePoint(a.identity, verts[i].s, verts[i].t);
    mesh.uvs.col(static_cast<Eigen::Index>(i)) =
        Eigen::Vector2d((verts[i].s + 1) / 2, (verts[i].t + 1) / 2);
  }
  std::vector<Eigen::Vector3i> tris;
  for (int r = 0; r + 1 < kRows; ++r) {
    for (int c = 0; c + 1 < kColumns; ++c) {
      // The quad between rows r and r+1: row r is its bottom; if row r is the mouth row
      // the quad lies above the line and takes the upper copies, and vice versa.
      auto idx = [&](int rr, int cc) {
        const int k = rr * kColumns + cc;
        if (rr == mouth_row) return r == mouth_row ? upper_index[k] : lower_index[k];
        return upper_index[k];
      };
      const int a0 = idx(r, c), a1 = idx(r, c + 1), a2 = idx(r + 1, c + 1), a3 = idx(r + 1, c);
      tris.emplace_back(a0, a1, a2);
      tris.emplace_back(a0, a2, a3);
    }
  }
  mesh.faces.resize(3, static_cast<Eigen::Index>(tris.size()));
  for (size_t i = 0; i < tris.size(); ++i) mesh.faces.col(static_cast<Eigen::Index>(i)) = tris[i];
  mesh.face_uvs = mesh.faces;

  for (const std::string& label : ScanActorLabels()) {
    Eigen::Matrix3Xd d(3, mesh.vertices.cols());
    for (size_t i = 0; i < verts.size(); ++i)
      d.col(static_cast<Eigen::Index>(i)) =
          AuDisplacement(label, verts[i].s, verts[i].t, verts[i].upper, a.identity);
    a.model.labels.push_back(label);
    a.model.deltas.push_back(d);
  }
  a.texture_png = SkinTexture(seed);
  return a;
}

}  // namespace facestudy::actors
