#include "stimuli/model/mesh.h"

#include <Eigen/Geometry>
#include <cctype>
#include <utility>

#include "facestudy/common/ascii.h"

namespace facestudy::model {

std::string CanonicalAuLabel(const std::string& name) {
  if (name.size() < 3 || !StartsWithIgnoringCase(name, "AU")) return "";
  size_t i = 2;
  int number = 0, digits = 0;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i])) && digits < 3) {
    number = number * 10 + (name[i] - '0');
    ++i, ++digits;
  }
  if (digits == 0 || digits > 2 || number == 0) return "";
  std::string side;
  if (i < name.size()) {
    const char c = AsciiUpper(name.substr(i, 1))[0];
    if ((c != 'L' && c != 'R') || i + 1 != name.size()) return "";
    side = c;
  }
  char buf[8];
  std::snprintf(buf, sizeof buf, "AU%02d", number);
  return buf + side;
}

std::string CanonicalLookLabel(const std::string& name) {
  const std::string low = AsciiLower(name);
  using Spelling = std::pair<const char*, const char*>;  // (lower case, canonical)
  for (const auto& [dir_low, dir] : {Spelling{"down", "Down"}, Spelling{"in", "In"},
                                     Spelling{"out", "Out"}, Spelling{"up", "Up"}})
    for (const auto& [tail, side] : {Spelling{"_l", "_L"}, Spelling{"left", "_L"},
                                     Spelling{"_r", "_R"}, Spelling{"right", "_R"}})
      if (low == std::string("eyelook") + dir_low + tail)
        return std::string("eyeLook") + dir + side;
  return "";
}

int BlendshapeModel::Find(const std::string& label) const {
  const std::string c = CanonicalAuLabel(label);
  for (int i = 0; i < shape_count(); ++i)
    if (labels[i] == c) return i;
  return -1;
}

Eigen::Matrix3Xf VertexNormals(const Eigen::Matrix3Xf& v, const Eigen::Matrix3Xi& f) {
  Eigen::Matrix3Xf n = Eigen::Matrix3Xf::Zero(3, v.cols());
  for (Eigen::Index i = 0; i < f.cols(); ++i) {
    const Eigen::Vector3f a = v.col(f(0, i)), b = v.col(f(1, i)), c = v.col(f(2, i));
    const Eigen::Vector3f fn = (b - a).cross(c - a);  // length = 2 x area
    n.col(f(0, i)) += fn, n.col(f(1, i)) += fn, n.col(f(2, i)) += fn;
  }
  for (Eigen::Index i = 0; i < n.cols(); ++i) {
    const float len = n.col(i).norm();
    if (len > 0)
      n.col(i) /= len;
    else
      n.col(i) = Eigen::Vector3f::UnitZ();
  }
  return n;
}

}  // namespace facestudy::model
