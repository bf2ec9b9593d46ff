#include "facestudy/common/ascii.h"

namespace facestudy {

namespace {
char Lower(char c) {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}
char Upper(char c) {
  return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
}
}  // namespace

std::string AsciiUpper(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = Upper(c);
  return out;
}

std::string AsciiLower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = Lower(c);
  return out;
}

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (Lower(a[i]) != Lower(b[i])) return false;
  return true;
}

bool StartsWithIgnoringCase(std::string_view text, std::string_view affix) {
  return text.size() >= affix.size() && EqualsIgnoringCase(text.substr(0, affix.size()), affix);
}

bool EndsWithIgnoringCase(std::string_view text, std::string_view affix) {
  return text.size() >= affix.size() &&
         EqualsIgnoringCase(text.substr(text.size() - affix.size()), affix);
}

std::string LowerExtension(const std::filesystem::path& path) {
  return AsciiLower(path.extension().string());
}

bool HasExtension(const std::filesystem::path& path, std::string_view extension) {
  return EndsWithIgnoringCase(path.filename().string(), extension);
}

}  // namespace facestudy
