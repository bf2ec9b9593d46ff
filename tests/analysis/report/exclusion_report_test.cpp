// The report's section "Exclusions", read as people read it: the declared rules in words
// with their units, n before and after, a row per rule broken with the participant's
// value and the bound, "Nobody was excluded." when nobody was, a study without rules
// saying so, and no protocol key or code name in the prose; exclusions.csv as the
// protocol names the rules.
#include "analysis/report/exclusion_report.h"

#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "analysis/study/exclusions.h"

namespace facestudy::report {
namespace {

using study::ExclusionRule;
using study::Trial;

// P1 answers after 0.3 s and always left; P2 after 1.4 s, always left; P3 after 1.2 s,
// both sides; P4 like P3. One catch trial of P3.
study::StudyTables Tables() {
  study::StudyTables t;
  int k = 0;
  for (int i = 0; i < 8; ++i)
    for (const auto& [p, rt, left] : {std::tuple{"P1", 0.3, true},
                                      {"P2", 1.4, true},
                                      {"P3", 1.2, i % 2 == 0},
                                      {"P4", 1.2, i % 2 == 1}}) {
      Trial tr;
      tr.participant = p, tr.expression = "E1", tr.block = 1, tr.trial = ++k;
      tr.response_left = left, tr.a_left = true, tr.chose_a = left, tr.rt_s = rt;
      t.trials.push_back(tr);
    }
  t.trials.back().catch_correct = 1;
  return t;
}

std::string Section(const study::ExclusionResult& r, const std::vector<ExclusionRule>& rules) {
  Document doc("Study");
  AddExclusionReport(r, rules, doc);
  return ToMarkdown(doc);
}

TEST(ExclusionReport, StatesTheRulesWhoWasExcludedAndWhy) {
  const std::vector<ExclusionRule> rules{{"median_rt_below", 0.6, 20}, {"one_side_above", 0.9, 21}};
  const study::ExclusionResult r = study::ApplyExclusions(Tables(), rules);
  const std::string md = Section(r, rules);
  EXPECT_NE(md.find("## Exclusions\n"), std::string::npos) << md;
  EXPECT_NE(md.find("- a median response time below 0.6 s\n"), std::string::npos) << md;
  EXPECT_NE(md.find("- one side chosen in more than 90 % of the trials\n"), std::string::npos);
  EXPECT_NE(md.find("4 participants before the exclusions, 2 after."), std::string::npos) << md;
  EXPECT_NE(md.find("2 participants excluded"), std::string::npos) << md;
  EXPECT_NE(md.find("| participant | rule | value | bound |"), std::string::npos) << md;
  EXPECT_NE(md.find("| P1 | median response time | 0.3 s | below 0.6 s |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| P1 | one side chosen | 100 % | above 90 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| P2 | one side chosen | 100 % | above 90 % |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| P3 |"), std::string::npos);
  EXPECT_NE(md.find("1 catch trial was left out of the analysis"), std::string::npos) << md;
  EXPECT_EQ(md.find("Nobody was excluded"), std::string::npos);
  // Words for people: no protocol key, no code name.
  for (const char* code : {"_below", "_above", "median\\_rt", "ReportNumber", "nan", "undefined"})
    EXPECT_EQ(md.find(code), std::string::npos) << code << " in\n" << md;
  Document doc("Study");
  AddExclusionReport(r, rules, doc);
  EXPECT_NE(ToHtml(doc).find("Exclusions</h2>"), std::string::npos);
}

TEST(ExclusionReport, SaysWhenNobodyWasExcludedAndWhenNoRulesWereDeclared) {
  const std::vector<ExclusionRule> loose{{"median_rt_below", 0.2, 5}};
  const std::string nobody = Section(study::ApplyExclusions(Tables(), loose), loose);
  EXPECT_NE(nobody.find("- a median response time below 0.2 s\n"), std::string::npos) << nobody;
  EXPECT_NE(nobody.find("4 participants before the exclusions, 4 after."), std::string::npos);
  EXPECT_NE(nobody.find("Nobody was excluded."), std::string::npos) << nobody;
  EXPECT_EQ(nobody.find("| participant |"), std::string::npos);

  const std::string none = Section(study::ApplyExclusions(Tables(), {}), {});
  EXPECT_NE(none.find("The study declared no exclusion rules: all 4 participants are analysed."),
            std::string::npos)
      << none;

  // A rule without data: its note, in the section.
  const std::vector<ExclusionRule> focus{{"focus_losses_above", 3, 5}};
  const std::string no_data = Section(study::ApplyExclusions(Tables(), focus), focus);
  EXPECT_NE(no_data.find("- the page losing focus more than 3 times\n"), std::string::npos)
      << no_data;
  EXPECT_NE(no_data.find("no trial records focus losses"), std::string::npos) << no_data;
}

TEST(ExclusionReport, RulesInWordsCarryTheirUnits) {
  EXPECT_EQ(ExclusionRuleWords({"catch_correct_below", 0.8}),
            "fewer than 80 % of the catch trials answered right");
  EXPECT_EQ(ExclusionRuleWords({"early_answers_above", 0.25}),
            "more than 25 % of the answers given before the clips had played once");
  EXPECT_EQ(ExclusionRuleWords({"dropped_refreshes_above", 0.125}),
            "more than 12.5 % of the trials dropping a display refresh");
  EXPECT_EQ(ExclusionRuleWords({"median_rt_below", 0.45}), "a median response time below 0.45 s");
}

TEST(ExclusionReport, CsvRowsNameTheRulesAsTheProtocolDoes) {
  const std::vector<ExclusionRule> rules{{"median_rt_below", 0.6, 20}, {"one_side_above", 0.9, 21}};
  const auto rows = ExclusionCsvRows(study::ApplyExclusions(Tables(), rules));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"participant", "rule", "value", "bound"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"P1", "median_rt_below", "0.3", "0.6"}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{"P1", "one_side_above", "1", "0.9"}));
  EXPECT_EQ(rows[3], (std::vector<std::string>{"P2", "one_side_above", "1", "0.9"}));
  EXPECT_EQ(ExclusionCsvRows(study::ApplyExclusions(Tables(), {})).size(), 1u);
}

}  // namespace
}  // namespace facestudy::report
