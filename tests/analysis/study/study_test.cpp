#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "analysis/report/study_report.h"
#include "analysis/study/study_analysis.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/random.h"
#include "tests/analysis/study_fixtures.h"
#include "tests/temp_dir.h"

namespace facestudy::study {
namespace {
using study_fixtures::Synthetic;
namespace fs = std::filesystem;

TEST(StudyAnalysis, PreferenceScoresTTestsAndAnovaShape) {
  const std::vector<double> pa = {0.5, 0.9, 0.8, 0.5};
  StudyTables t = Synthetic(19, 4, 6, pa);
  const StudyResults r = AnalyzeStudy(t);
  ASSERT_EQ(r.participants.size(), 19u);
  ASSERT_EQ(r.expressions, (std::vector<std::string>{"E0", "E1", "E2", "E3"}));
  // Preference of P0 for E1 is the fraction of its 6 trials choosing A.
  int chose = 0;
  for (const auto& tr : t.trials)
    if (tr.participant == "P0" && tr.expression == "E1") chose += tr.chose_a;
  EXPECT_DOUBLE_EQ(r.preference(0, 1), chose / 6.0);
  EXPECT_TRUE(r.per_expression[1].significant);
  EXPECT_LT(r.per_expression[1].p_holm, 0.001);
  EXPECT_FALSE(r.per_expression[0].significant && r.per_expression[0].p < 0.001);
  EXPECT_EQ(r.rm_anova.df1, 3);
  EXPECT_EQ(r.rm_anova.df2, 54);
  EXPECT_LT(r.rm_anova.p, 0.001);
  EXPECT_EQ(r.block_trend.df2, 3);  // expressions - 1
  ASSERT_TRUE(r.glmm.has_value());
  EXPECT_GT(r.glmm->beta[0], 0);
  EXPECT_EQ(r.paper_table.size(), 9u);
}

TEST(StudyAnalysis, ParticipantMissingAnExpressionIsLeftOutOfRepeatedMeasuresOnly) {
  StudyTables t = Synthetic(10, 3, 2, {0.6, 0.7, 0.8});
  std::erase_if(t.trials,
                [](const Trial& tr) { return tr.participant == "P3" && tr.expression == "E2"; });
  const StudyResults r = AnalyzeStudy(t);
  EXPECT_EQ(r.rm_excluded, std::vector<std::string>{"P3"});
  EXPECT_EQ(r.rm_anova.n, 9);
  EXPECT_EQ(r.per_expression[2].n, 9);
  EXPECT_EQ(r.per_expression[0].n, 10);
  bool noted = false;
  for (const auto& n : r.notes)
    noted |= n.find("left out of the repeated-measures tests") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(StudyAnalysis, ConstantColumnGivesAnUndefinedCorrelationNeverNaN) {
  const StudyResults r = AnalyzeStudy(Synthetic(12, 4, 2, {0.5, 0.6, 0.7, 0.8}));
  const CorrelationResult* games = nullptr;
  for (const auto& c : r.correlations)
    if (c.x == "male" && c.y == "exp_games") games = &c;
  ASSERT_NE(games, nullptr);
  EXPECT_FALSE(games->r.has_value());
  const fs::path dir = test::TempPath("report");
  report::WriteStudyReport(r, dir);
  for (const char* f :
       {"results.json", "report.md", "report.html", "correlations.csv", "expressions.csv"}) {
    std::ifstream in(dir / f);
    const std::string s((std::istreambuf_iterator<char>(in)), {});
    EXPECT_FALSE(s.empty()) << f;
    EXPECT_EQ(s.find("nan"), std::string::npos) << f;
    EXPECT_EQ(s.find("NaN"), std::string::npos) << f;
  }
  EXPECT_TRUE(fs::file_size(dir / "figure6.png") > 1000);
  EXPECT_TRUE(fs::file_size(dir / "figure6.svg") > 1000);
  fs::remove_all(dir);
}

// The report is read by people: its statistics are written as the field writes them
// ("F(df1, df2) = ..."), and no name of the program's code (a function called in the
// prose, a CamelCase identifier followed by "(") stands in its text.
TEST(StudyReport, ProseWritesStatisticsAsTheyArePublishedAndNoCodeNames) {
  const StudyResults r = AnalyzeStudy(Synthetic(12, 4, 3, {0.5, 0.6, 0.7, 0.8}));
  const fs::path dir = test::TempPath("report_prose");
  report::WriteStudyReport(r, dir);
  std::ifstream in(dir / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), {});
  fs::remove_all(dir);
  EXPECT_NE(md.find("F(3, 33) = "), std::string::npos) << "the ANOVA over 4 items, 12 people";
  EXPECT_NE(md.find("F(1, "), std::string::npos) << "the trend over blocks";
  EXPECT_EQ(md.find("ReportNumber"), std::string::npos);
  for (size_t i = 0; i + 1 < md.size(); ++i) {
    if (!(md[i] >= 'A' && md[i] <= 'Z') ||
        (i > 0 && std::isalnum(static_cast<unsigned char>(md[i - 1]))))
      continue;
    size_t j = i + 1;
    bool inner_capital = false;
    while (j < md.size() && std::isalnum(static_cast<unsigned char>(md[j])))
      inner_capital |=
          md[j] >= 'A' && md[j] <= 'Z' && std::islower(static_cast<unsigned char>(md[j - 1])),
          ++j;
    EXPECT_FALSE(inner_capital && j < md.size() && md[j] == '(')
        << "a code name in the report: " << md.substr(i, j - i + 1);
  }
}

// A set without head speeds (a lab's own movies) gets no correlation with head speed:
// n = 0 says nothing. The others stay, and a note says what was left out and why.
TEST(StudyAnalysis, AMetricNoItemHasGetsNoCorrelationButANote) {
  StudyTables t = Synthetic(12, 4, 2, {0.5, 0.6, 0.7, 0.8});
  for (auto& m : t.metrics) m.head_speed_mm_s = std::nan("");
  const StudyResults r = AnalyzeStudy(t);
  bool speed = false, duration = false;
  for (const auto& c : r.correlations) {
    speed |= c.y == "head_speed_mm_s";
    duration |= c.y == "duration_s" && c.n == 4;
  }
  EXPECT_FALSE(speed);
  EXPECT_TRUE(duration);
  bool noted = false;
  for (const auto& n : r.notes) noted |= n.find("no value of head_speed_mm_s") != std::string::npos;
  EXPECT_TRUE(noted);
  const fs::path dir = test::TempPath("report_nospeed");
  report::WriteStudyReport(r, dir);
  std::ifstream in(dir / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), {});
  fs::remove_all(dir);
  EXPECT_EQ(md.find("line: head speed"), std::string::npos) << "Figure 6 draws no such line";
}

// alpha outside (0, 1) is refused by its field's name before anything is computed (even
// tables with no trials); inside, it is the line `significant` draws at p.
TEST(StudyAnalysis, AlphaOutsideZeroToOneIsRefusedByItsFieldName) {
  const StudyTables t = Synthetic(12, 2, 4, {0.75, 0.5});
  for (double alpha : {0.0, 1.0, -0.1, 1.5, std::nan("")}) {
    StudyAnalysisOptions o;
    o.alpha = alpha, o.mixed_model = false;
    for (const StudyTables& tables : {t, StudyTables{}}) {
      try {
        AnalyzeStudy(tables, o);
        ADD_FAILURE() << "alpha " << alpha << " accepted";
      } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "`alpha`: must lie between 0 and 1");
      }
    }
  }
  StudyAnalysisOptions o;
  o.mixed_model = false;
  auto e0 = [&] {
    for (const ExpressionResult& r : AnalyzeStudy(t, o).per_expression)
      if (r.expression == "E0") return r;
    ADD_FAILURE() << "no E0";
    return ExpressionResult{};
  };
  const double p = e0().p;
  ASSERT_GT(p, 0);
  ASSERT_LT(p, 0.5);
  o.alpha = p * 1.01;
  EXPECT_TRUE(e0().significant);
  o.alpha = p * 0.99;
  EXPECT_FALSE(e0().significant);
}

// Every participant prefers every expression exactly half the time, but in blocks of
// 1 of 3, 2 of 3 and 2 of 4: the block means' trend scores equal up to rounding.
TEST(StudyAnalysis, EveryPreferenceAtOneHalfIsUndefinedNotAnError) {
  StudyTables t;
  const std::vector<std::vector<int>> blocks = {{1, 0, 0}, {1, 1, 0}, {1, 0, 1, 0}};
  for (int p = 0; p < 5; ++p) {
    int k = 0;
    for (int e = 0; e < 7; ++e)
      for (int b = 0; b < 3; ++b)
        for (int chose : blocks[static_cast<size_t>(b)]) {
          Trial tr;
          tr.participant = "P" + std::to_string(p);
          tr.expression = "E" + std::to_string(e);
          tr.block = b + 1, tr.trial = ++k, tr.a_left = true;
          tr.chose_a = chose, tr.response_left = chose, tr.rt_s = 1.0;
          t.trials.push_back(tr);
        }
  }
  StudyResults r;
  ASSERT_NO_THROW(r = AnalyzeStudy(t));
  for (const auto& e : r.per_expression) {
    EXPECT_EQ(e.mean, 0.5) << e.expression;
    EXPECT_TRUE(std::isnan(e.t) && std::isnan(e.p)) << e.expression;
    EXPECT_FALSE(e.significant) << e.expression;
  }
  EXPECT_TRUE(std::isnan(r.rm_anova.F));
  EXPECT_FALSE(std::isfinite(r.block_trend.F));  // no variance over expressions: a limit
  const fs::path dir = test::TempPath("half");
  ASSERT_NO_THROW(report::WriteStudyReport(r, dir));
  std::ifstream in(dir / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(md.find("undefined"), std::string::npos);
  fs::remove_all(dir);
}

void WriteText(const fs::path& p, const std::string& s) {
  std::ofstream(p) << s;
}

TEST(StudyTables, BadInputNamesFileLineAndProblem) {
  const fs::path dir = test::TempPath("tables");
  fs::create_directories(dir);
  auto expect = [&](const std::string& text, const std::string& needle, int line) {
    WriteText(dir / "t.csv", text);
    try {
      formats::ReadTrials(dir / "t.csv");
      ADD_FAILURE() << "no error for " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(e.line(), line) << e.what();
    }
  };
  const std::string head = "participant,expression,block,trial,a_side,response,chose_a,rt_s\n";
  expect("participant,expression,block,trial,response\n", "missing columns: a_side, chose_a, rt_s",
         1);
  expect(head + "P1,Happy,1,1,left,left,1,0.9\nP1,Sad,1,2,up,left,1,1.0\n",
         "a_side 'up' is not left or right", 3);
  expect(head + "P1,Happy,1,1,left,right,1,0.9\n", "contradicts", 2);
  expect(head + "P1,Happy,1,1,left,left,yes,0.9\n", "chose_a 'yes' is not 0 or 1", 2);
  expect(head + "P1,Happy,1.5,1,left,left,1,0.9\n", "block '1.5' is not an integer", 2);
  expect(head + "P1,\"Happy, sort of\",1,1,left,left\n", "row has 6 fields", 2);
  fs::remove_all(dir);
}

TEST(CsvTable, QuotedFieldsAndBom) {
  const CsvTable t = ParseCsvTable("\xEF\xBB\xBFname,text\nA,\"x, \"\"y\"\"\"\nB,z\n", "q.csv");
  EXPECT_EQ(t.header[0], "name");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], "x, \"y\"");
  EXPECT_EQ(t.lines[1], 3);
}

}  // namespace
}  // namespace facestudy::study
