#pragma once
// One exclusion rule as a protocol declares it ([exclusion] name = bound): its name, its
// bound and where it was declared, the rules there are, and the check of a bound. Apart
// from exclusions.h (which applies the rules to a study's tables) so that the analysis
// plan (analysis_plan.h), which study_tables.h holds, can carry rules without a cycle.
// The rules and their units: exclusions.h.

#include <string>

namespace facestudy::study {

struct ExclusionRule {
  std::string name;  // one of kExclusionRuleNames
  double bound = 0;  // in the rule's unit (exclusions.h lists them)
  int line = 0;      // in the protocol, for messages; 0: not from a file
};

inline const char* const kExclusionRuleNames[] = {
    "catch_correct_below", "median_rt_below",
    "one_side_above",      "early_answers_above",
    "focus_losses_above",  "dropped_refreshes_above",
    "bt500_outside_above", "hidden_reference_below_90_above"};

// The two rules of a rating study's observer screening (rating_screening.h), applied by the
// ratings analysis; a study of choices has no data for them.
inline constexpr const char* kBt500Rule = "bt500_outside_above";
inline constexpr const char* kMushraRule = "hidden_reference_below_90_above";

// "" when `rule` names a known rule whose bound lies in its range, else the problem in
// words ("one_side_above must lie between 0.5 and 1", "unknown rule 'fast'; the rules
// are ...").
std::string CheckExclusionRule(const ExclusionRule& rule);

}  // namespace facestudy::study
