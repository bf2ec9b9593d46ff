#pragma once
// The exclusions a study declared and applied (analysis/study/exclusions.h) in its report:
// the section "Exclusions" (the rules in words, n before and after, who was left out and
// why) and the table exclusions.csv.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "analysis/report/report_document.h"
#include "analysis/study/exclusions.h"

namespace facestudy::report {

// A rule in words, for people: "a median response time below 0.6 s", "one side chosen
// in more than 90 % of the trials" (fractions in percent, times in s, counts as counts).
std::string ExclusionRuleWords(const study::ExclusionRule& rule);

// Appends the section "Exclusions" to `doc`: the declared `rules` in words (or that none
// were declared, so everyone is analysed), the participants before and after, then a
// table of who was excluded by which rule (participant, the rule in words, the
// participant's value and the bound, in the rule's unit) or "Nobody was excluded.", the
// catch trials left out of the analysis, and the rules' notes (a rule without data).
void AddExclusionReport(const study::ExclusionResult& result,
                        const std::vector<study::ExclusionRule>& rules, Document& doc);

// exclusions.csv: a header row (participant, rule, value, bound), then one row per rule
// broken (ExclusionResult::exclusions, in its order): the rule's name as the protocol
// writes it, value and bound in the rule's unit (fractions 0-1, s, counts), "%.6g".
std::vector<std::vector<std::string>> ExclusionCsvRows(const study::ExclusionResult& result);

// results.json's "exclusions": the declared rules (rule, bound), participants before and
// after, who was excluded, the catch trials left out, each exclusion (participant, rule,
// value, bound) and the rules' notes.
nlohmann::json ExclusionJson(const study::ExclusionResult& result,
                             const std::vector<study::ExclusionRule>& rules);

}  // namespace facestudy::report
