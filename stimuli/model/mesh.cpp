#include "stimuli/model/mesh.h"

#include <cctype>

namespace facestudy::model {

std::string CanonicalAuLabel(const std::string& name) {
  if (name.size() < 3 || std::toupper(static_cast<unsigned char>(name[0])) != 'A' ||
      std::toupper(static_cast<unsigned char>(name[1])) != 'U')
    return "";
  size_t i = 2;
  int number = 0, digits = 0;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i])) && digits < 3) {
    number = number * 10 + (name[i] - '0');
    ++i, ++digits;
  }
  if (digits == 0 || digits > 2 || number == 0) return "";
  std::string side;
  if (i < name.size()) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(name[i])));
    if ((c != 'L' && c != 'R') || i + 1 != name.size()) return "";
    side = c;
  }
  char buf[8];
  std::snprintf(buf, sizeof buf, "AU%02d", number);
  return buf + side;
}

int BlendshapeModel::Find(const std::string& label) const {
  const std::string c = CanonicalAuLabel(label);
  for (int i = 0; i < shape_count(); ++i)
    if (labels[i] == c) return i;
  return -1;
}

}  // namespace facestudy::model
