// The checks of whole-number flags: counts, ranges and seeds, with messages in words.
#include <charconv>
#include <cstdint>
#include <string>
#include <system_error>

#include "runner/cli/commands.h"

namespace facestudy::cli {

CLI::Validator WholeNumber(long long lo, long long hi) {
  const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        long long v = 0;
        const char* end = s.data() + s.size();
        const auto [at, ec] = std::from_chars(s.data(), end, v);
        if (s.empty() || ec == std::errc::invalid_argument || at != end)
          return "'" + s + "' is not a whole number (" + range + ")";
        if (ec == std::errc::result_out_of_range || v < lo || v > hi)
          return s + " is not in " + range;
        return {};
      },
      "INT " + range);
}

const CLI::Validator& SeedNumber() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        uint64_t seed = 0;
        const char* end = s.data() + s.size();
        const auto [at, ec] = std::from_chars(s.data(), end, seed);
        if (s.empty() || ec != std::errc() || at != end)
          return "'" + s + "' is not a seed: a whole number from 0 to 2^64-1";
        return {};
      },
      "SEED 0 to 2^64-1");
  return v;
}

}  // namespace facestudy::cli
