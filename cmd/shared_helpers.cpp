// What the commands share: the checks of number flags (finite numbers, counts, ranges and
// seeds, with messages in words), warnings on stderr, the flags for the Options fields
// that library messages name, and the observer model's flags.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "cmd/commands.h"
#include "facestudy/common/units.h"
#include "runner/simulate/observer_overrides.h"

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

void PrintWarnings(const std::string& file, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings)
    std::fprintf(stderr, "facestudy: warning: %s: %s\n", file.c_str(), w.c_str());
}

const CLI::Validator& LengthUnitFlag() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        const std::optional<LengthUnit> u = ParseLengthUnit(s);
        if (!u) return "'" + s + "' is not a unit of length (" + kLengthUnitChoices + ")";
        s = facestudy::LengthUnitName(*u);
        return {};
      },
      "mm|cm|m");
  return v;
}

const CLI::Validator& FiniteNumber() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        const double d = std::strtod(s.c_str(), &end);
        if (end == s.c_str() || *end != '\0' || !std::isfinite(d))
          return "'" + s + "' is not a finite number";
        return {};
      },
      "FINITE");
  return v;
}

// The command line's names for the Options fields that library messages name.
std::string WithFlags(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    const size_t open = text.find('`', i);
    const size_t close = open == std::string::npos ? open : text.find('`', open + 1);
    if (close == std::string::npos) {
      out.append(text, i, std::string::npos);
      break;
    }
    out.append(text, i, open - i);
    std::string field = text.substr(open + 1, close - open - 1);
    if (field == "allow_finished") {
      field = "again";  // the one field whose flag is not its name
    } else {
      for (char& c : field)
        if (c == '_') c = '-';
    }
    out += "--" + field;
    i = close + 1;
  }
  return out;
}

void AddObserverOptions(CLI::App* cmd, simulate::ObserverModel& model, std::string& observer,
                        bool lapse) {
  cmd->add_option("--speed-slope", model.speed_slope,
                  "Observer model: change of the logit of preferring A per SD of head speed")
      ->check(FiniteNumber())
      ->capture_default_str();
  cmd->add_option("--intercept", model.intercept,
                  "Observer model: logit of preferring A at average metrics")
      ->check(FiniteNumber())
      ->capture_default_str();
  if (lapse)
    cmd->add_option("--lapse", model.lapse, "Observer model: lapse rate, 0 to 1")
        ->check(FiniteNumber() & CLI::Range(0.0, 1.0))
        ->capture_default_str();
  cmd->add_option("--observer", observer,
                  "Observer model TOML (docs/observer.md; `facestudy observer fit` and `power "
                  "--pilot` write one); the model's flags given beside it override its values");
}

simulate::ObserverModel ObserverFromOptions(const CLI::App& cmd, const std::string& file,
                                            const simulate::ObserverModel& flags) {
  // The value of `flag` when the command line gave it, else none.
  auto given = [&cmd](const char* flag, double value) -> std::optional<double> {
    const CLI::Option* o = cmd.get_option_no_throw(flag);
    return o && o->count() > 0 ? std::optional<double>(value) : std::nullopt;
  };
  simulate::ObserverOverrides o;
  o.intercept = given("--intercept", flags.intercept);
  o.speed_slope = given("--speed-slope", flags.speed_slope);
  o.lapse = given("--lapse", flags.lapse);
  o.worth = flags.worth, o.question_worth = flags.question_worth;
  return simulate::ObserverModelOf(file, o);
}

}  // namespace facestudy::cli
