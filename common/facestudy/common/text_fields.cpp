#include "facestudy/common/text_fields.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "facestudy/common/input_error.h"
#include "facestudy/common/regular_file.h"

namespace facestudy {

std::vector<std::string_view> SplitFields(std::string_view line, char sep) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t p = line.find(sep, start);
    out.push_back(
        line.substr(start, p == std::string_view::npos ? std::string_view::npos : p - start));
    if (p == std::string_view::npos) break;
    start = p + 1;
  }
  return out;
}

double ParseNumber(std::string_view text, const std::string& file, int line,
                   const std::string& what) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r'))
    text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size())
    throw InputError(file, line, what + ": '" + std::string(text) + "' is not a number");
  if (std::isnan(v)) throw InputError(file, line, what + " is NaN");
  if (std::isinf(v)) throw InputError(file, line, what + " is infinite");
  return v;
}

long long ParseInteger(std::string_view text, const std::string& file, int line,
                       const std::string& what, long long lo, long long hi) {
  const double v = ParseNumber(text, file, line, what);
  if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) || v != std::floor(v))
    throw InputError(file, line,
                     what + ": '" + std::string(text) + "' is not a whole number from " +
                         std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<long long>(v);
}

std::vector<std::string> SplitList(std::string_view text, const std::string& source,
                                   const std::string& what, char sep) {
  std::vector<std::string> out;
  auto trim = [](std::string_view t) {
    while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
    while (!t.empty() && (t.back() == ' ' || t.back() == '\t' || t.back() == '\r')) t.remove_suffix(1);
    return t;
  };
  if (trim(text).empty()) return out;
  for (std::string_view item : SplitFields(text, sep)) {
    item = trim(item);
    if (item.empty())
      throw InputError(source, 0, what + ": '" + std::string(text) + "' has an empty item");
    out.emplace_back(item);
  }
  return out;
}

std::vector<long long> ParseIntegerList(std::string_view text, const std::string& source,
                                        const std::string& what, long long lo, long long hi) {
  std::vector<long long> out;
  for (const std::string& item : SplitList(text, source, what))
    out.push_back(ParseInteger(item, source, 0, what, lo, hi));
  return out;
}

std::string FormatMm(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  std::string s(buf);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t p = text.find('\n', start);
    if (p == std::string_view::npos) p = text.size();
    lines.push_back(text.substr(start, p - start));
    start = p + 1;
  }
  return lines;
}

std::string ReadWholeFile(const std::string& path) {
  RequireRegularFile(path);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path, 0, "cannot be opened");
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(path, 0, "cannot be read");
  std::string bytes(static_cast<size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), size)) throw InputError(path, 0, "cannot be read");
  return bytes;
}

}  // namespace facestudy
