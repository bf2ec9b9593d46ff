// The C3D reader's parameter section: groups and parameters by name, and typed reads.
#include "stimuli/mocap/c3d_reader.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "facestudy/common/ascii.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/text_fields.h"

#include "stimuli/mocap/c3d_codec.h"

namespace facestudy::mocap::c3d_detail {

namespace {

// How a message names a parameter: by its name where that is printable ASCII (the C3D
// manual asks for A-Z, 0-9 and _), else by its place, never as the raw bytes.
std::string ParameterPlace(const std::string& name, size_t pos) {
  bool readable = !name.empty();
  for (const char ch : name) {
    const unsigned char c = static_cast<unsigned char>(ch);
    readable = readable && c > 0x20 && c < 0x7f;
  }
  if (readable) return "parameter " + name;
  return "a parameter with an unreadable name (byte " + std::to_string(pos) + ")";
}

}  // namespace

void Reader::ParseParameters(size_t start, int declared_blocks) {
  const size_t declared_end = start + static_cast<size_t>(std::max(declared_blocks, 1)) * kBlock;
  const size_t end = std::min(size_, declared_end);
  std::map<int, std::string> groups;
  struct Pending {
    int group_id;
    std::string name;
    Parameter p;
  };
  std::vector<Pending> pending;
  size_t pos = start + 4;
  while (pos + 2 <= end) {
    const int nchars = static_cast<int8_t>(b_[pos]);
    const int id = static_cast<int8_t>(b_[pos + 1]);
    if (nchars == 0 || id == 0) break;
    const size_t len = static_cast<size_t>(std::abs(nchars));
    const size_t name_at = pos + 2;
    const size_t offset_at = name_at + len;
    if (offset_at + 2 > end) Fail("byte " + std::to_string(pos), "parameter section truncated");
    const std::string name =
        AsciiUpper(std::string_view(reinterpret_cast<const char*>(b_ + name_at), len));
    const int offset = static_cast<uint16_t>(codec_.I16(b_ + offset_at));
    const std::string place = ParameterPlace(name, pos);
    size_t q = offset_at + 2;
    if (id < 0) {
      groups[-id] = name;
    } else {
      if (q + 2 > end) Fail(place, "parameter section truncated");
      Parameter p;
      p.type = static_cast<int8_t>(b_[q]);
      const int ndims = b_[q + 1];
      q += 2;
      if (q + static_cast<size_t>(ndims) > end) Fail(place, "truncated dimensions");
      for (int d = 0; d < ndims; ++d) p.dims.push_back(b_[q + d]);
      q += static_cast<size_t>(ndims);
      const int elem = std::abs(p.type);
      if (elem != 1 && elem != 2 && elem != 4)
        Fail(place, "unknown data type " + std::to_string(p.type));
      const size_t bytes = p.count() * static_cast<size_t>(elem);
      if (q + bytes > size_) Fail(place, "data runs past the end of the file");
      p.data = b_ + q;
      pending.push_back({id, name, p});
    }
    if (offset == 0) break;
    pos = offset_at + static_cast<size_t>(offset);
  }
  if (pos > declared_end && declared_end < size_)
    Warn("parameters run past the " + std::to_string(declared_blocks) +
         " parameter blocks the header declares");
  for (auto& e : pending) {
    auto g = groups.find(e.group_id);
    std::string key = g == groups.end() ? std::string("#") : g->second;
    if (g == groups.end()) key.append(std::to_string(e.group_id));
    key.append(":").append(e.name);
    params_[key] = e.p;
  }
}

std::optional<double> Reader::Number(const std::string& group, const std::string& name,
                                     size_t i) const {
  const Parameter* p = Find(group, name);
  if (!p || p->count() <= i) return std::nullopt;
  switch (p->type) {
    case 1:
      return static_cast<double>(p->data[i]);
    case 2:
      return static_cast<double>(codec_.I16(p->data + 2 * i));
    case 4:
      return static_cast<double>(codec_.F32(p->data + 4 * i));
    default:
      return std::nullopt;
  }
}

std::vector<std::string> Reader::Strings(const std::string& group, const std::string& name) const {
  std::vector<std::string> out;
  const Parameter* p = Find(group, name);
  if (!p || p->type != -1 || p->dims.empty()) return out;
  const size_t width = static_cast<size_t>(p->dims[0]);
  const size_t n = p->dims.size() >= 2 ? p->count() / std::max<size_t>(width, 1) : 1;
  for (size_t i = 0; i < n && width > 0; ++i) {
    std::string s(reinterpret_cast<const char*>(p->data + i * width), width);
    const auto nul = s.find('\0');
    if (nul != std::string::npos) s.resize(nul);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.pop_back();
    size_t lead = 0;
    while (lead < s.size() && s[lead] == ' ') ++lead;
    out.push_back(s.substr(lead));
  }
  return out;
}

}  // namespace facestudy::mocap::c3d_detail
