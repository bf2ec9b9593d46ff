#pragma once
// Units of length, the one place for them. Inside the program every length is in
// millimetres; a file or a flag that says "mm", "cm" or "m" (any case) is read through
// ParseLengthUnit, and an unknown unit is the caller's InputError (readers that only warn
// say so in their own words).

#include <optional>
#include <string_view>

namespace facestudy {

enum class LengthUnit { kMm, kCm, kM };

// "mm", "cm" or "m", ASCII case ignored, surrounding blanks dropped; nullopt otherwise.
std::optional<LengthUnit> ParseLengthUnit(std::string_view text);

// Millimetres in one `unit`: 1, 10 or 1000.
double MillimetresPer(LengthUnit unit);

// "mm", "cm" or "m".
const char* LengthUnitName(LengthUnit unit);

// "mm, cm or m", for messages.
inline constexpr const char* kLengthUnitChoices = "mm, cm or m";

}  // namespace facestudy
