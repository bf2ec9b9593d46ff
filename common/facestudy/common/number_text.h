#pragma once
// One number as text through a printf format ("%.3f"), for tables, reports and figures.

#include <cstdio>
#include <string>

namespace facestudy {

// `format` must take exactly one double; the text is cut at 63 bytes.
inline std::string NumberText(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

}  // namespace facestudy
