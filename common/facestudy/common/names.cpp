#include "facestudy/common/names.h"

#include <cstdio>

#include "facestudy/common/input_error.h"

namespace facestudy {

namespace {

bool IsAlnum(unsigned char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
}

bool HasControl(std::string_view v) {
  for (unsigned char c : v)
    if (c < 0x20 || c == 0x7f) return true;
  return false;
}

}  // namespace

bool IsValidId(std::string_view v) {
  if (v.empty() || v.size() > kMaxIdLength) return false;
  for (unsigned char c : v)
    if (!IsAlnum(c)) return false;
  return true;
}

bool IsValidLabel(std::string_view v) {
  if (v.empty() || v.size() > kMaxIdLength || HasControl(v)) return false;
  if (v == "." || v == ".." || v.front() == ' ' || v.back() == ' ') return false;
  return v.find('/') == std::string_view::npos && v.find('\\') == std::string_view::npos;
}

std::string Printable(std::string_view v) {
  std::string out;
  for (size_t i = 0; i < v.size() && out.size() < 80; ++i) {
    const unsigned char c = static_cast<unsigned char>(v[i]);
    if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out.push_back(static_cast<char>(c));
    }
  }
  if (out.size() >= 80 && v.size() > 80) out += "...";
  return out;
}

void CheckId(std::string_view value, const std::string& what, const std::string& source, int line) {
  if (IsValidId(value)) return;
  throw InputError(source, line,
                   what + " '" + Printable(value) + "' must be 1 to " +
                       std::to_string(kMaxIdLength) +
                       " letters and digits (A-Z, a-z, 0-9): it names files");
}

void CheckLabel(std::string_view value, const std::string& what, const std::string& source,
                int line) {
  if (IsValidLabel(value)) return;
  throw InputError(source, line,
                   what + " '" + Printable(value) + "' must be 1 to " +
                       std::to_string(kMaxIdLength) +
                       " printable characters, without '/', '\\', control characters or "
                       "leading or trailing spaces");
}

std::filesystem::path Under(const std::filesystem::path& folder, std::string_view relative,
                            const std::string& what, const std::string& source) {
  namespace fs = std::filesystem;
  const std::string shown = Printable(relative);
  if (relative.empty() || HasControl(relative) || relative.find('\\') != std::string_view::npos)
    throw InputError(source, 0, what + " '" + shown + "' is not a plain relative path");
  const fs::path rel(relative);
  if (rel.is_absolute() || rel.has_root_name() || rel.has_root_directory())
    throw InputError(source, 0,
                     what + " '" + shown + "' is absolute; it must stay in " + folder.string());
  for (const auto& part : rel)
    if (part == "..")
      throw InputError(source, 0, what + " '" + shown + "' leads out of " + folder.string());
  return folder / rel;
}

}  // namespace facestudy
