#include "facestudy/common/units.h"

#include "facestudy/common/ascii.h"

namespace facestudy {

std::optional<LengthUnit> ParseLengthUnit(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r'))
    text.remove_suffix(1);
  for (LengthUnit u : {LengthUnit::kMm, LengthUnit::kCm, LengthUnit::kM})
    if (EqualsIgnoringCase(text, LengthUnitName(u))) return u;
  return std::nullopt;
}

double MillimetresPer(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kCm:
      return 10.0;
    case LengthUnit::kM:
      return 1000.0;
    case LengthUnit::kMm:
      break;
  }
  return 1.0;
}

const char* LengthUnitName(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kCm:
      return "cm";
    case LengthUnit::kM:
      return "m";
    case LengthUnit::kMm:
      break;
  }
  return "mm";
}

}  // namespace facestudy
