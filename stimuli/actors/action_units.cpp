#include "stimuli/actors/action_units.h"

#include <cmath>

namespace facestudy::actors {

namespace {
using L = AuComponent::Lip;
using V = Eigen::Vector3d;
constexpr double M = kMouthT;
constexpr double C = kMouthHalfWidth;

AuComponent Comp(double s, double t, double rs, double rt, V d, L lip = L::kAny) {
  return {s, t, rs, rt, d, lip, s != 0.0};
}

std::vector<ActionUnitSpec> MakeCatalogue() {
  return {
      {"AU01",
       "Inner Brow Raiser",
       {Comp(0.14, 0.46, 0.13, 0.10, V(0, 8, 0.5)), Comp(0.0, 0.62, 0.25, 0.12, V(0, 3, 0))}},
      {"AU02",
       "Outer Brow Raiser",
       {Comp(0.50, 0.45, 0.16, 0.10, V(0.5, 8, 0)), Comp(0.42, 0.6, 0.2, 0.12, V(0, 3, 0))}},
      {"AU04",
       "Brow Lowerer",
       {Comp(0.18, 0.43, 0.16, 0.09, V(-3, -6, -1)), Comp(0.0, 0.40, 0.07, 0.08, V(0, -2, 1.5))}},
      {"AU05", "Upper Lid Raiser", {Comp(kEyeS, kEyeT + 0.045, 0.11, 0.04, V(0, 3.5, -0.5))}},
      {"AU06",
       "Cheek Raiser",
       {Comp(0.43, 0.06, 0.16, 0.10, V(0.5, 5, 2)),
        Comp(kEyeS, kEyeT - 0.06, 0.12, 0.04, V(0, 2.2, 0.5)),
        Comp(0.62, 0.27, 0.08, 0.08, V(-1, 0.5, 0))}},
      {"AU07",
       "Lid Tightener",
       {Comp(kEyeS, kEyeT - 0.05, 0.11, 0.035, V(-0.5, 2.6, 0.3)),
        Comp(kEyeS, kEyeT + 0.04, 0.1, 0.03, V(0, -1.2, 0))}},
      {"AU09",
       "Nose Wrinkler",
       {Comp(0.09, 0.16, 0.07, 0.09, V(0, 4, 1)),
        Comp(0.0, M + 0.09, 0.15, 0.06, V(0, 2, 0), L::kUpper),
        Comp(0.12, 0.40, 0.08, 0.07, V(0, -2.5, 0))}},
      {"AU10",
       "Upper Lip Raiser",
       {Comp(0.12, M + 0.06, 0.12, 0.07, V(0, 5, 1.5), L::kUpper),
        Comp(0.2, M + 0.2, 0.12, 0.08, V(0.5, 2, 0.5))}},
      {"AU11", "Nasolabial Deepener", {Comp(0.24, M + 0.22, 0.07, 0.1, V(1.5, 2, 1.2))}},
      {"AU12",
       "Lip Corner Puller",
       {Comp(C, M, 0.09, 0.07, V(7, 6, -3)), Comp(0.36, M + 0.17, 0.12, 0.1, V(1.5, 2.5, 1)),
        Comp(0.14, M, 0.1, 0.05, V(2, 1.5, -0.5))}},
      {"AU13",
       "Sharp Lip Puller",
       {Comp(C, M, 0.06, 0.05, V(2.5, 7, -1)), Comp(0.34, M + 0.1, 0.07, 0.06, V(0.5, 2.5, 1))}},
      {"AU14",
       "Dimpler",
       {Comp(C, M, 0.06, 0.05, V(2.5, 0.5, -4)), Comp(C + 0.06, M, 0.06, 0.05, V(0.5, 0, -2))}},
      {"AU15",
       "Lip Corner Depressor",
       {Comp(C, M, 0.08, 0.07, V(0.8, -6, 0)),
        Comp(C - 0.05, M - 0.12, 0.1, 0.08, V(0, -2.5, 0.3))}},
      {"AU16",
       "Lower Lip Depressor",
       {Comp(0.11, M - 0.05, 0.1, 0.05, V(0.5, -5, 1.5), L::kLower)}},
      {"AU17",
       "Chin Raiser",
       {Comp(0.0, -0.80, 0.22, 0.12, V(0, 5, 2)),
        Comp(0.0, M - 0.05, 0.2, 0.05, V(0, 3, 2.2), L::kLower)}},
      {"AU18",
       "Lip Pucker",
       {Comp(C, M, 0.1, 0.08, V(-6, 0, 3)), Comp(0.0, M, 0.22, 0.07, V(0, 0, 4))}},
      {"AU20",
       "Lip Stretcher",
       {Comp(C, M, 0.12, 0.08, V(7, -2, -1)), Comp(0.42, M - 0.12, 0.12, 0.1, V(2, -1.5, 0))}},
      {"AU22",
       "Lip Funneler",
       {Comp(0.0, M + 0.04, 0.22, 0.05, V(0, 1.5, 5), L::kUpper),
        Comp(0.0, M - 0.04, 0.22, 0.05, V(0, -1.5, 5), L::kLower)}},
      {"AU23",
       "Lip Tightener",
       {Comp(0.0, M + 0.04, 0.25, 0.05, V(0, -1.2, -2.2), L::kUpper),
        Comp(0.0, M - 0.04, 0.25, 0.05, V(0, 1.2, -2.2), L::kLower),
        Comp(C, M, 0.06, 0.05, V(-2.2, 0, 0))}},
      {"AU24",
       "Lip Pressor",
       {Comp(0.0, M + 0.04, 0.22, 0.05, V(0, -1.5, -1), L::kUpper),
        Comp(0.0, M - 0.04, 0.22, 0.05, V(0, 1.5, -1), L::kLower)}},
      {"AU25",
       "Lips Part",
       {Comp(0.0, M - 0.03, 0.22, 0.05, V(0, -4, 0.3), L::kLower),
        Comp(0.0, M + 0.03, 0.22, 0.04, V(0, 1.2, 0), L::kUpper)}},
      {"AU26",
       "Jaw Drop",
       {Comp(0.0, -0.78, 0.75, 0.42, V(0, -11, -3), L::kLower),
        Comp(0.0, M - 0.04, 0.26, 0.08, V(0, -3, 0), L::kLower),
        Comp(C + 0.1, M - 0.05, 0.12, 0.1, V(-1, -2, 0))}},
      {"AU27",
       "Mouth Stretch",
       {Comp(0.0, -0.78, 0.75, 0.42, V(0, -20, -5), L::kLower),
        Comp(0.0, M - 0.04, 0.26, 0.08, V(0, -5, 0), L::kLower),
        Comp(C, M, 0.08, 0.08, V(-3, -3, 0))}},
      {"AU28",
       "Lip Suck",
       {Comp(0.0, M + 0.04, 0.22, 0.05, V(0, -1, -4), L::kUpper),
        Comp(0.0, M - 0.04, 0.22, 0.05, V(0, 1, -4), L::kLower)}},
      {"AU38", "Nostril Dilator", {Comp(0.12, -0.16, 0.05, 0.05, V(2.5, 0, 0.5))}},
      {"AU39", "Nostril Compressor", {Comp(0.12, -0.16, 0.05, 0.05, V(-2, 0, -0.3))}},
      {"AU41", "Lid Droop", {Comp(kEyeS, kEyeT + 0.05, 0.12, 0.04, V(0, -3, 0.2))}},
      {"AU45",
       "Blink",
       {Comp(kEyeS, kEyeT + 0.03, 0.13, 0.045, V(0, -8.5, 0.8)),
        Comp(kEyeS, kEyeT - 0.05, 0.1, 0.03, V(0, 1, 0))}},
  };
}

const char* const kSided[] = {"AU01", "AU02", "AU04", "AU06", "AU07", "AU10",
                              "AU12", "AU14", "AU15", "AU20", "AU45"};
}  // namespace

const std::vector<ActionUnitSpec>& AuCatalogue() {
  static const std::vector<ActionUnitSpec> catalogue = MakeCatalogue();
  return catalogue;
}

const ActionUnitSpec* FindAu(const std::string& label) {
  for (const auto& a : AuCatalogue())
    if (a.label == label) return &a;
  return nullptr;
}

bool HasSides(const std::string& label) {
  for (const char* s : kSided)
    if (label == s) return true;
  return false;
}

Eigen::Vector3d AuDisplacement(const std::string& label, double s, double t, double upper,
                               const Identity& id) {
  std::string base = label;
  double side = 1.0;
  if (!label.empty() && (label.back() == 'L' || label.back() == 'R')) {
    base = label.substr(0, label.size() - 1);
    // The actor's left is the viewer's right (+s).
    const double sign = label.back() == 'L' ? 1.0 : -1.0;
    side = 1.0 / (1.0 + std::exp(-sign * s / 0.03));
  }
  const ActionUnitSpec* spec = FindAu(base);
  if (!spec) return Eigen::Vector3d::Zero();
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (const auto& c : spec->components) {
    const double lip = c.lip == L::kUpper ? upper : c.lip == L::kLower ? 1.0 - upper : 1.0;
    if (lip <= 0) continue;
    for (int mirror = 0; mirror < (c.mirror ? 2 : 1); ++mirror) {
      const double cs = mirror ? -c.s : c.s;
      const double a = (s - cs) / c.rs, b = (t - c.t) / c.rt;
      const double g = std::exp(-(a * a + b * b)) * lip;
      if (g < 1e-6) continue;
      Eigen::Vector3d v = c.displacement_mm;
      if (mirror) v.x() = -v.x();
      d += g * v;
    }
  }
  return side * d * (id.half_height_mm / 96.0);
}

}  // namespace facestudy::actors
