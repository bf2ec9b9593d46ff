#pragma once
// One number as text through a printf format ("%.3f"), for tables, reports and figures;
// ReportNumber with the one rule for NaN and infinities.

#include <cstdio>
#include <string>

namespace facestudy {

// `format` must take exactly one double; the text is cut at 63 bytes.
inline std::string NumberText(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

// A number for a person to read (reports, figures, notes), with the one rule for what is
// not a number: NaN is "undefined", infinities "inf" and "-inf".
inline constexpr const char* kUndefinedText = "undefined";  // a value that does not exist

inline std::string ReportNumber(const char* format, double v) {
  if (v != v) return kUndefinedText;
  if (v > 1.7976931348623157e308) return "inf";
  if (v < -1.7976931348623157e308) return "-inf";
  return NumberText(format, v);
}

}  // namespace facestudy
