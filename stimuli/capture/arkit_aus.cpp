#include "stimuli/capture/arkit_aus.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <numbers>

#include "facestudy/common/ascii.h"
#include "stimuli/actors/facs_table.h"
#include "stimuli/model/facexmodel_convert.h"

namespace facestudy::capture {

namespace {

std::vector<std::string> MakeNames() {
  std::vector<std::string> n;
  for (const char* side : {"Left", "Right"})
    for (const char* s : {"eyeBlink", "eyeLookDown", "eyeLookIn", "eyeLookOut", "eyeLookUp",
                          "eyeSquint", "eyeWide"})
      n.push_back(std::string(s) + side);
  for (const char* s : {"jawForward", "jawLeft", "jawRight", "jawOpen", "mouthClose", "mouthFunnel",
                        "mouthPucker", "mouthLeft", "mouthRight"})
    n.emplace_back(s);
  for (const char* s : {"mouthSmile", "mouthFrown", "mouthDimple", "mouthStretch"})
    for (const char* side : {"Left", "Right"}) n.push_back(std::string(s) + side);
  for (const char* s : {"mouthRollLower", "mouthRollUpper", "mouthShrugLower", "mouthShrugUpper"})
    n.emplace_back(s);
  for (const char* s : {"mouthPress", "mouthLowerDown", "mouthUpperUp", "browDown"})
    for (const char* side : {"Left", "Right"}) n.push_back(std::string(s) + side);
  n.emplace_back("browInnerUp");
  n.emplace_back("browOuterUpLeft");
  n.emplace_back("browOuterUpRight");
  n.emplace_back("cheekPuff");
  n.emplace_back("cheekSquintLeft");
  n.emplace_back("cheekSquintRight");
  n.emplace_back("noseSneerLeft");
  n.emplace_back("noseSneerRight");
  n.emplace_back("tongueOut");
  return n;
}

std::string Lower(std::string_view s) { return AsciiLower(s); }

// ICT shape name -> ARKit index, for every ARKit shape that has ICT shapes. ARKit's
// unsided browInnerUp and cheekPuff stand for both of ICT's sides.
std::map<std::string, int> IctToArkit() {
  std::map<std::string, int> m;
  const auto& names = ArkitBlendshapeNames();
  const auto& ict = model::FaceXModelExpressionNames();
  for (int i = 0; i < static_cast<int>(names.size()); ++i) {
    const std::string shape = actors::IctShapeName(names[i]);
    if (!shape.empty()) {
      m[shape] = i;
      continue;
    }
    for (const char* side : {"_L", "_R"})
      if (std::find(ict.begin(), ict.end(), names[i] + side) != ict.end()) m[names[i] + side] = i;
  }
  return m;
}

bool HasSides(const std::string& label) {
  return actors::FindFacsEntry(label + "L") != nullptr;
}

}  // namespace

const std::vector<std::string>& ArkitBlendshapeNames() {
  static const std::vector<std::string> names = MakeNames();
  return names;
}

int ArkitIndex(std::string_view column) {
  static const std::map<std::string, int> index = [] {
    std::map<std::string, int> m;
    const auto& n = ArkitBlendshapeNames();
    for (int i = 0; i < static_cast<int>(n.size()); ++i) m[Lower(n[i])] = i;
    return m;
  }();
  const auto it = index.find(Lower(column));
  return it == index.end() ? -1 : it->second;
}

ArkitToAus::ArkitToAus(const std::vector<bool>& present)
    : solver_([] {
        solve::BoundedLsOptions o;
        o.upper = 1.0;
        return o;
      }()) {
  const std::map<std::string, int> ict = IctToArkit();
  // Rows of T: the ICT shapes (one ARKit shape may stand for two of them).
  std::vector<std::string> rows;
  for (const auto& [shape, arkit] : ict)
    if (present[static_cast<size_t>(arkit)]) {
      rows.push_back(shape);
      shape_of_row_.push_back(arkit);
    }
  std::vector<Eigen::VectorXd> columns;
  for (const actors::FacsEntry& e : actors::FacsTable()) {
    const bool sided = e.label.back() == 'L' || e.label.back() == 'R';
    if (!sided && HasSides(e.label)) continue;  // its sides stand for it
    Eigen::VectorXd col = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rows.size()));
    bool complete = true;
    for (const actors::ShapeTerm& t : e.terms) {
      const auto r = std::find(rows.begin(), rows.end(), t.shape);
      if (r == rows.end()) {
        complete = false;
        break;
      }
      col(r - rows.begin()) += t.weight;
    }
    if (!complete) continue;
    labels_.push_back(e.label);
    columns.push_back(col);
  }
  const auto k = static_cast<Eigen::Index>(labels_.size());
  Tt_.resize(k, static_cast<Eigen::Index>(rows.size()));
  p_.resize(k);
  for (Eigen::Index j = 0; j < k; ++j) {
    const Eigen::VectorXd& c = columns[static_cast<size_t>(j)];
    Tt_.row(j) = c.transpose();
    p_(j) = c.sum() / static_cast<double>((c.array() > 0).count());
  }
  if (k > 0) {
    const Eigen::MatrixXd G = Tt_ * Tt_.transpose() + 1e-4 * Eigen::MatrixXd::Identity(k, k);
    solver_.SetGram(G);
  }
  w_ = Eigen::VectorXd::Zero(k);
}

const Eigen::VectorXd& ArkitToAus::Map(const Eigen::VectorXd& s) {
  if (labels_.empty()) return w_;
  Eigen::VectorXd d(static_cast<Eigen::Index>(shape_of_row_.size()));
  for (size_t r = 0; r < shape_of_row_.size(); ++r)
    d(static_cast<Eigen::Index>(r)) = s(shape_of_row_[r]);
  solver_.Solve(Tt_ * d - 1e-3 * p_, w_);
  return w_;
}

bool ArkitLookGaze(const std::vector<int>& column_of_shape, const Eigen::VectorXd& s,
                   double deg_per_weight, Eigen::Vector4d& out) {
  const auto& n = ArkitBlendshapeNames();
  auto at = [&](const std::string& name) -> double {
    const auto i = static_cast<size_t>(std::find(n.begin(), n.end(), name) - n.begin());
    return s(static_cast<Eigen::Index>(i));
  };
  for (const char* name :
       {"eyeLookInLeft", "eyeLookOutLeft", "eyeLookUpLeft", "eyeLookDownLeft", "eyeLookInRight",
        "eyeLookOutRight", "eyeLookUpRight", "eyeLookDownRight"}) {
    const auto i = static_cast<size_t>(std::find(n.begin(), n.end(), name) - n.begin());
    if (column_of_shape[i] < 0) return false;
  }
  const double k = deg_per_weight * std::numbers::pi / 180;
  // The left eye looks out toward the actor's left, the right eye in toward it.
  out << k * (at("eyeLookOutLeft") - at("eyeLookInLeft")),
      k * (at("eyeLookDownLeft") - at("eyeLookUpLeft")),
      k * (at("eyeLookInRight") - at("eyeLookOutRight")),
      k * (at("eyeLookDownRight") - at("eyeLookUpRight"));
  return true;
}

}  // namespace facestudy::capture
