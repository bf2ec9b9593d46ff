// The report's section on every condition pair, read as people read it: for a study of
// three conditions it comes right after the opening paragraph, names each pair by its
// conditions ("ours vs baseline") with the first condition's share in percent and its
// interval, says the tail in words and holds no code name; pairs.csv reads back with one
// row per pair and item. For the paper's one pair the section comes after the paper's
// sections, which keep their order.
#include "analysis/report/pair_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "analysis/report/study_report.h"
#include "analysis/study/study_analysis.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/random.h"
#include "tests/analysis/study_fixtures.h"
#include "tests/temp_dir.h"

namespace facestudy::report {
namespace {
namespace fs = std::filesystem;
using study::StudyTables;
using study::Trial;
using study_fixtures::ThreeConditions;

// A three-condition study that declares its conditions' order.
StudyTables WithConditions(StudyTables t) {
  t.conditions = {"ours", "baseline", "lowres"};
  return t;
}

// The paper's design without a questionnaire (study_fixtures.h's Synthetic, its
// participants table left out).
StudyTables PaperAB(int P, int E, int B, const std::vector<double>& pa) {
  StudyTables t = study_fixtures::Synthetic(P, E, B, pa);
  t.participants.clear();
  return t;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The report's section headings ("## ..."), in order.
std::vector<std::string> Headings(const std::string& md) {
  std::vector<std::string> out;
  std::istringstream in(md);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("## ", 0) == 0) out.push_back(line.substr(3));
  return out;
}

// The text of the section headed `heading`, up to the next section.
std::string Section(const std::string& md, const std::string& heading) {
  const size_t at = md.find("\n## " + heading + "\n");
  if (at == std::string::npos) return "";
  const size_t end = md.find("\n## ", at + 1);
  return md.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

// Wins of `first` in its trials against `second`, counted from the trials themselves.
std::pair<int, int> WinsAndTrials(const StudyTables& t, const std::string& first,
                                  const std::string& second, const std::string& item = "") {
  int wins = 0, n = 0;
  for (const Trial& tr : t.trials) {
    if (!item.empty() && tr.expression != item) continue;
    const bool ab = tr.condition_a == first && tr.condition_b == second;
    const bool ba = tr.condition_a == second && tr.condition_b == first;
    if (!ab && !ba) continue;
    wins += ab ? tr.chose_a : 1 - tr.chose_a, ++n;
  }
  return {wins, n};
}

// The share in percent; the report rounds it to a whole number (either way at a half).
double Percent(int wins, int n) {
  return 100.0 * wins / n;
}

class PairReport : public test::TempDir {};

TEST_F(PairReport, ThreeConditionsLeadWithEveryPairNamedByItsConditions) {
  StudyTables t = ThreeConditions(20, 2, 3);
  t.conditions = {"ours", "baseline", "lowres"};
  const study::StudyResults r = study::AnalyzeStudy(t);
  ASSERT_EQ(r.pairs.pairs.size(), 3u);
  const ReportSummary sum = WriteStudyReport(r, dir_);
  const std::string md = Read(dir_ / "report.md");

  const std::vector<std::string> h = Headings(md);
  ASSERT_FALSE(h.empty());
  EXPECT_EQ(h.front(), "Every pair of conditions") << "the study's own question comes first";
  const size_t section = md.find("## Every pair of conditions");
  EXPECT_LT(md.find(" participants, "), section) << "after the opening paragraph";
  EXPECT_LT(section, md.find("![Figure 6"));
  EXPECT_LT(section, md.find("## Preference per item"));  // a lab's study: its items

  // "| ours vs baseline | 160 | 69 % [61, 76] | t | df | p | d [lo, hi] | BF10 | p (Holm) |"
  const std::string s = Section(md, "Every pair of conditions");
  const auto [wins, n] = WinsAndTrials(t, "ours", "baseline");
  ASSERT_EQ(n, 20 * 2 * 4);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      s, m, std::regex(R"(\| ours vs baseline( \\\*)? \| 160 \| (\d+) % \[(\d+), (\d+)\] \|)")))
      << s;
  const int share = std::stoi(m[2]), low = std::stoi(m[3]), high = std::stoi(m[4]);
  EXPECT_NEAR(share, Percent(wins, n), 0.5 + 1e-9);
  EXPECT_LT(low, share);
  EXPECT_GT(high, share);
  EXPECT_GT(high - low, 8) << "an exact 95 % interval of 160 trials is about 15 points wide";
  EXPECT_LT(high - low, 20);
  EXPECT_NE(s.find("| ours vs lowres"), std::string::npos);
  EXPECT_NE(s.find("| baseline vs lowres"), std::string::npos);
  EXPECT_NE(s.find("p (two-tailed)"), std::string::npos) << "the tail in words";
  EXPECT_NE(s.find("| BF10 |"), std::string::npos);
  EXPECT_NE(s.find("p (Holm)"), std::string::npos);
  // The per-item table: one row per item, a share with its interval per pair.
  const auto [wins2, n2] = WinsAndTrials(t, "baseline", "lowres", "E2");
  ASSERT_EQ(n2, 40);
  ASSERT_TRUE(std::regex_search(
      s, m,
      std::regex(
          R"(\| E2 \| \d+ % \[\d+, \d+\] \| \d+ % \[\d+, \d+\] \| (\d+) % \[\d+, \d+\] \|)")))
      << s;
  EXPECT_NEAR(std::stoi(m[1]), Percent(wins2, n2), 0.5 + 1e-9);

  // Words for people: no code names, no condition the study does not have.
  EXPECT_EQ(md.find("technique A"), std::string::npos);
  EXPECT_EQ(md.find("ReportNumber"), std::string::npos);
  EXPECT_EQ(s.find('_'), std::string::npos) << s;
  EXPECT_EQ(s.find("::"), std::string::npos) << s;
  EXPECT_EQ(s.find("nan"), std::string::npos) << s;
  EXPECT_NE(Read(dir_ / "report.html").find("<h2>Every pair of conditions</h2>"),
            std::string::npos);

  // pairs.csv: per pair, its row over items and one per item.
  const CsvTable csv = ReadCsvTable(dir_ / "pairs.csv");
  EXPECT_EQ(csv.header,
            (std::vector<std::string>{"pair_first", "pair_second", "item", "trials", "wins",
                                      "share", "ci_low", "ci_high", "t", "df", "p", "p_adjusted",
                                      "d", "bf10", "bf_plus0", "bf_minus0"}));
  ASSERT_EQ(csv.rows.size(), 3u * (1 + 4));
  const auto& all = csv.rows[0];
  EXPECT_EQ(all[0], "ours");
  EXPECT_EQ(all[1], "baseline");
  EXPECT_EQ(all[2], "all");
  EXPECT_EQ(all[3], "160");
  EXPECT_EQ(all[4], std::to_string(wins));
  EXPECT_NEAR(CsvNumber(all[5], csv, 0, "share"), static_cast<double>(wins) / n, 1e-6);
  EXPECT_LT(CsvNumber(all[6], csv, 0, "ci_low"), CsvNumber(all[5], csv, 0, "share"));
  EXPECT_EQ(all[9], "19") << "df = participants - 1";
  EXPECT_EQ(csv.rows[1][2], "E0");
  EXPECT_EQ(csv.rows[1][3], "40");
  EXPECT_EQ(csv.rows[5][0], "ours");
  EXPECT_EQ(csv.rows[5][1], "lowres");
  EXPECT_EQ(csv.rows[5][2], "all");

  // Every file written is counted, pairs.csv among them.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file();
  EXPECT_EQ(sum.files, files);
}

TEST_F(PairReport, OneTailedTestSaysItsTailAndGivesItsBayesFactor) {
  study::StudyAnalysisOptions o;
  o.pairs.tail = stats::Tail::kGreater;
  const study::StudyResults r = study::AnalyzeStudy(WithConditions(ThreeConditions(12, 2, 4)), o);
  WriteStudyReport(r, dir_);
  const std::string s = Section(Read(dir_ / "report.md"), "Every pair of conditions");
  EXPECT_NE(s.find("p (one-tailed, toward the first condition)"), std::string::npos) << s;
  EXPECT_NE(s.find("| BF+0 |"), std::string::npos) << s;
  EXPECT_EQ(s.find("BF10"), std::string::npos) << s;
}

TEST_F(PairReport, ThePapersOnePairComesAfterThePapersSections) {
  const StudyTables t = PaperAB(12, 4, 2, {0.5, 0.9, 0.8, 0.6});
  const study::StudyResults r = study::AnalyzeStudy(t);
  ASSERT_EQ(r.pairs.pairs.size(), 1u);
  WriteStudyReport(r, dir_);
  const std::string md = Read(dir_ / "report.md");
  std::vector<std::string> paper{"Preference per expression",
                                 "Repeated-measures ANOVA (expression)", "Correlations",
                                 "Learning across blocks", "Side bias"};
  if (r.glmm) paper.push_back("Mixed-effects logistic regression");
  paper.push_back("The paper beside ours");
  if (r.ranking) paper.push_back("Conditions ranked");
  paper.push_back("Every pair of conditions");
  std::vector<std::string> h = Headings(md);
  if (!h.empty() && h.back() == "Notes") h.pop_back();
  EXPECT_EQ(h, paper);
  EXPECT_LT(md.find(" participants, "), md.find("![Figure 6"));
  const std::string s = Section(md, "Every pair of conditions");
  const auto [wins, n] = WinsAndTrials(t, "A", "B");
  ASSERT_EQ(n, 12 * 4 * 2);
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(s, m, std::regex(R"(\| A vs B( \\\*)? \| 96 \| (\d+) % \[\d+, \d+\] \|)")))
      << s;
  EXPECT_NEAR(std::stoi(m[2]), Percent(wins, n), 0.5 + 1e-9);
  EXPECT_EQ(ReadCsvTable(dir_ / "pairs.csv").rows.size(), 1u + 4);
}

}  // namespace
}  // namespace facestudy::report
