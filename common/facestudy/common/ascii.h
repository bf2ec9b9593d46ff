#pragma once
// ASCII case rules, the one place for them: file extensions, unit names, column headers
// and keys compared without regard to case. Bytes outside A-Z are left as they are (no
// locale is consulted, so "I" never becomes a dotless i).

#include <filesystem>
#include <string>
#include <string_view>

namespace facestudy {

// `text` with A-Z as a-z / a-z as A-Z.
std::string AsciiLower(std::string_view text);
std::string AsciiUpper(std::string_view text);

// True when `a` and `b` are equal but for ASCII case.
bool EqualsIgnoringCase(std::string_view a, std::string_view b);

// True when `text` starts / ends with `affix`, ASCII case ignored.
bool StartsWithIgnoringCase(std::string_view text, std::string_view affix);
bool EndsWithIgnoringCase(std::string_view text, std::string_view affix);

// The extension of `path` in lower case, dot included (".c3d"); empty when it has none.
std::string LowerExtension(const std::filesystem::path& path);

// True when `path` ends in `extension` (".csv", or a double one like ".tar.gz"), ASCII case
// ignored.
bool HasExtension(const std::filesystem::path& path, std::string_view extension);

}  // namespace facestudy
