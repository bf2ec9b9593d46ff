#include "runner/protocol/exclusion_reader.h"

#include <algorithm>
#include <iterator>
#include <vector>

#include "analysis/study/exclusion_rule.h"
#include "facestudy/common/input_error.h"
#include "runner/protocol/toml_fields.h"

namespace facestudy::protocol {

namespace {

// What a TOML value that is not a number is, in words.
std::string Kind(const toml::node& n) {
  if (n.is_string()) return "text";
  if (n.is_boolean()) return "true or false";
  if (n.is_array()) return "a list";
  if (n.is_table()) return "a table";
  return "a date or time";
}

}  // namespace

void ReadExclusion(const toml::table& root, const std::string& file, Protocol& p) {
  if (!root.get("exclusion")) return;
  const toml::table& t = fields::Table(root, file, "exclusion", false);
  std::vector<study::ExclusionRule> rules;
  for (auto&& [key, value] : t) {
    study::ExclusionRule rule;
    rule.name = std::string(key.str());
    rule.line = fields::Line(value);
    // The name first: a value of an unknown rule has no unit to be wrong in.
    if (std::find_if(std::begin(study::kExclusionRuleNames), std::end(study::kExclusionRuleNames),
                     [&](const char* n) { return rule.name == n; }) ==
        std::end(study::kExclusionRuleNames))
      throw InputError(file, rule.line, study::CheckExclusionRule(rule) + " (in [exclusion])");
    if (!value.is_number())
      throw InputError(file, rule.line,
                       rule.name + " must be a number, its bound (not " + Kind(value) + ")");
    rule.bound = *value.value<double>();
    if (const std::string range = study::CheckExclusionRule(rule); !range.empty())
      throw InputError(file, rule.line, range);
    // No [catch] table, no catch trials: the rule could never exclude anyone. ReadCatch
    // has read [catch] before (ReadProtocol's order).
    if (rule.name == "catch_correct_below" && !p.catch_trials.any())
      throw InputError(file, rule.line,
                       "catch_correct_below needs catch trials: add a [catch] table");
    rules.push_back(rule);
  }
  std::stable_sort(
      rules.begin(), rules.end(),
      [](const study::ExclusionRule& a, const study::ExclusionRule& b) { return a.line < b.line; });
  p.analysis.exclusions.insert(p.analysis.exclusions.end(), rules.begin(), rules.end());
}

}  // namespace facestudy::protocol
