#pragma once
// InputError: the one exception type for bad user input (files, protocols, flags).
// The command line prints it as `facestudy: <file>[:<line>]: <problem>` and exits 2.
// Programmer bugs are assertions; expected outcomes are Summary fields, not exceptions.

#include <stdexcept>
#include <string>

namespace facestudy {

class InputError : public std::runtime_error {
 public:
  // file: the path as the user gave it; line: 1-based line (text formats) or 0 when the
  // place is not a line; place: free-form location for binary formats ("byte 512",
  // "parameter POINT:LABELS"), empty when line is used or nothing more precise is known.
  InputError(std::string file, int line, std::string problem, std::string place = {})
      : std::runtime_error(Format(file, line, place, problem)),
        file_(std::move(file)),
        line_(line),
        problem_(std::move(problem)),
        place_(std::move(place)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& problem() const { return problem_; }
  const std::string& place() const { return place_; }

 private:
  static std::string Format(const std::string& file, int line, const std::string& place,
                            const std::string& problem) {
    // Built with append(): GCC 12 warns falsely (-Wrestrict) on chained operator+.
    std::string s;
    s.reserve(file.size() + place.size() + problem.size() + 16);
    s.append(file);
    if (line > 0) s.append(":").append(std::to_string(line));
    if (!place.empty()) s.append(": ").append(place);
    s.append(": ").append(problem);
    return OneLine(s);
  }
  // Control bytes (a newline, a NUL inside a C3D parameter name) written as \xNN, so the
  // message is always one whole line.
  static std::string OneLine(const std::string& s) {
    static const char* hex = "0123456789abcdef";
    std::string out;
    out.reserve(s.size());
    for (const char ch : s) {
      const unsigned char c = static_cast<unsigned char>(ch);
      if (c >= 0x20 && c != 0x7f) {
        out.push_back(ch);
      } else {
        out.append("\\x").push_back(hex[c >> 4]);
        out.push_back(hex[c & 15]);
      }
    }
    return out;
  }
  std::string file_;
  int line_;
  std::string problem_;
  std::string place_;
};

}  // namespace facestudy
