#pragma once
// Small parsing pieces shared by the text readers (TRC, CSV, OBJ): splitting a line
// into fields and reading one number with the file and line in the error.

#include <string>
#include <string_view>
#include <vector>

namespace facestudy {

// Splits `line` at every `sep` (empty fields kept); a trailing '\r' is dropped first.
std::vector<std::string_view> SplitFields(std::string_view line, char sep);

// Parses a finite double; throws InputError(file, line, "<what>: '<text>' is not a number"
// or "... is NaN"/"... is infinite").
double ParseNumber(std::string_view text, const std::string& file, int line,
                   const std::string& what);

// Parses a whole number in [lo, hi] (written as an integer or as a float with no fraction,
// as some exporters do): "2e+99" or "3.5" is an InputError, never a value that wraps.
long long ParseInteger(std::string_view text, const std::string& file, int line,
                       const std::string& what, long long lo, long long hi);

// The items of a list written "a,b,c" (or with another `sep`): each with its blanks
// trimmed; an empty list gives no items, and an empty item (",," or a trailing ",") is
// an InputError(source, 0, "<what>: '<text>' has an empty item").
std::vector<std::string> SplitList(std::string_view text, const std::string& source,
                                   const std::string& what, char sep = ',');

// A list of whole numbers, each in [lo, hi] and parsed whole ("12x" and "1.5" refused):
// SplitList then ParseInteger, the errors naming `source`.
std::vector<long long> ParseIntegerList(std::string_view text, const std::string& source,
                                        const std::string& what, long long lo, long long hi);

// Formats a coordinate in mm with 6 decimals, trailing zeros trimmed.
std::string FormatMm(double v);

// Lines of `text` (split at '\n').
std::vector<std::string_view> SplitLines(std::string_view text);

// Whole file as bytes; throws InputError(path, 0, "cannot be opened").
std::string ReadWholeFile(const std::string& path);

}  // namespace facestudy
