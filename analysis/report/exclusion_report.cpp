#include "analysis/report/exclusion_report.h"

#include "analysis/report/json_number.h"

#include "facestudy/common/number_text.h"
#include "facestudy/formats/study_tables.h"

namespace facestudy::report {

namespace {

// What a rule measures, in words for a table cell, and its unit.
enum class Unit { kFraction, kSeconds, kCount };
struct RuleText {
  const char* name;
  const char* measure;  // "median response time"
  Unit unit;
};

constexpr RuleText kTexts[] = {
    {"catch_correct_below", "catch trials answered right", Unit::kFraction},
    {"median_rt_below", "median response time", Unit::kSeconds},
    {"one_side_above", "one side chosen", Unit::kFraction},
    {"early_answers_above", "answers before the clips had played once", Unit::kFraction},
    {"focus_losses_above", "times the page lost focus", Unit::kCount},
    {"dropped_refreshes_above", "trials dropping a display refresh", Unit::kFraction},
};

const RuleText& TextOf(const std::string& name) {
  for (const RuleText& t : kTexts)
    if (name == t.name) return t;
  static const RuleText unknown{"", "a rule of another version", Unit::kCount};
  return unknown;
}

// A value in the rule's unit: "92.5 %", "0.352 s", "3".
std::string InUnit(const std::string& rule, double v) {
  switch (TextOf(rule).unit) {
    case Unit::kFraction:
      return ReportNumber("%.3g", 100 * v) + " %";
    case Unit::kSeconds:
      return ReportNumber("%.3g", v) + " s";
    case Unit::kCount:
      break;
  }
  return ReportNumber("%g", v);
}

bool Below(const std::string& rule) {
  return rule.size() > 6 && rule.compare(rule.size() - 6, 6, "_below") == 0;
}

std::string Participants(int n) {
  return std::to_string(n) + (n == 1 ? " participant" : " participants");
}

}  // namespace

std::string ExclusionRuleWords(const study::ExclusionRule& r) {
  const std::string b = InUnit(r.name, r.bound);
  if (r.name == "catch_correct_below")
    return "fewer than " + b + " of the catch trials answered right";
  if (r.name == "median_rt_below") return "a median response time below " + b;
  if (r.name == "one_side_above") return "one side chosen in more than " + b + " of the trials";
  if (r.name == "early_answers_above")
    return "more than " + b + " of the answers given before the clips had played once";
  if (r.name == "focus_losses_above") return "the page losing focus more than " + b + " times";
  if (r.name == "dropped_refreshes_above")
    return "more than " + b + " of the trials dropping a display refresh";
  return std::string(TextOf(r.name).measure) + (Below(r.name) ? " below " : " above ") + b;
}

void AddExclusionReport(const study::ExclusionResult& r,
                        const std::vector<study::ExclusionRule>& rules, Document& doc) {
  doc.Heading("Exclusions");
  if (rules.empty()) {
    doc.Paragraph("The study declared no exclusion rules: all " +
                  Participants(r.participants_before) + " are analysed.");
  } else {
    doc.Paragraph(
        "Declared before the study, and applied before any analysis: a participant "
        "is left out of every analysis for any one of these:");
    std::vector<std::string> words;
    for (const study::ExclusionRule& rule : rules) words.push_back(ExclusionRuleWords(rule));
    doc.List(words);
    doc.Paragraph(Participants(r.participants_before) + " before the exclusions, " +
                  std::to_string(r.participants_after) + " after.");
    if (r.exclusions.empty()) {
      doc.Paragraph("Nobody was excluded.");
    } else {
      doc.Paragraph(Participants(static_cast<int>(r.excluded.size())) +
                    " excluded; a participant breaking several rules has a row for each:");
      DocTable t{{"participant", "rule", "value", "bound"}, {}, {}};
      for (const study::Exclusion& e : r.exclusions)
        t.rows.push_back({e.participant, TextOf(e.rule).measure, InUnit(e.rule, e.value),
                          (Below(e.rule) ? "below " : "above ") + InUnit(e.rule, e.bound)});
      doc.Table(t);
    }
  }
  if (r.catch_trials > 0)
    doc.Paragraph(std::to_string(r.catch_trials) +
                  (r.catch_trials == 1 ? " catch trial was" : " catch trials were") +
                  " left out of the analysis: their right answer is known in advance.");
  if (!r.notes.empty()) doc.List(r.notes);
}

std::vector<std::vector<std::string>> ExclusionCsvRows(const study::ExclusionResult& r) {
  std::vector<std::vector<std::string>> rows{{"participant", "rule", "value", "bound"}};
  for (const study::Exclusion& e : r.exclusions)
    rows.push_back(
        {e.participant, e.rule, formats::FormatNumber(e.value), formats::FormatNumber(e.bound)});
  return rows;
}

nlohmann::json ExclusionJson(const study::ExclusionResult& x,
                             const std::vector<study::ExclusionRule>& rules) {
  using nlohmann::json;
  json declared = json::array(), who = json::array();
  for (const auto& rule : rules)
    declared.push_back({{"rule", rule.name}, {"bound", JsonNumber(rule.bound)}});
  for (const auto& e : x.exclusions)
    who.push_back({{"participant", e.participant},
                   {"rule", e.rule},
                   {"value", JsonNumber(e.value)},
                   {"bound", JsonNumber(e.bound)}});
  return {{"rules", declared},
          {"participants_before", x.participants_before},
          {"participants_after", x.participants_after},
          {"excluded", x.excluded},
          {"catch_trials", x.catch_trials},
          {"exclusions", who},
          {"notes", x.notes}};
}

}  // namespace facestudy::report
