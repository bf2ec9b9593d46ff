// The report of a lab's own study is the lab's: its title is the study's name, its tests
// have the declared tails, its correlations are of its own questionnaire, and no word of
// Curio et al. 2006 (its techniques, its questionnaire, its sections) appears in it.
#include "analysis/report/study_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/analysis/study_fixtures.h"
#include "tests/temp_dir.h"

namespace facestudy::report {
namespace {
namespace fs = std::filesystem;
using study::StudyTables;

using LabReport = test::TempDir;

// The three-condition study with a plan and a questionnaire of its own: age (years) and
// familiarity with animation (1-7), answered by every participant.
StudyTables LabStudy() {
  StudyTables t = study_fixtures::ThreeConditions(12, 2, 5);
  t.conditions = {"ours", "baseline", "lowres"};
  t.plan.declared = true, t.plan.study_name = "lipsync_pilot";
  formats::QuestionnaireItem age{"age", "Age", "number"};
  age.unit = "years";
  formats::QuestionnaireItem familiarity{"familiarity", "Familiarity with animation", "scale"};
  familiarity.minimum = 1, familiarity.maximum = 7;
  t.plan.questionnaire = {age, familiarity};
  for (int p = 0; p < 12; ++p)
    t.participants.push_back(
        {"P" + std::to_string(p),
         {{"age", std::to_string(20 + p)}, {"familiarity", std::to_string(1 + (p * 3) % 7)}},
         0});
  return t;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST_F(LabReport, ALabsStudyIsReportedInItsOwnWords) {
  const study::StudyResults r = study::AnalyzeStudy(LabStudy());
  const ReportSummary sum = WriteStudyReport(r, dir_);
  const std::string md = ReadText(dir_ / "report.md");
  EXPECT_EQ(md.rfind("# lipsync_pilot\n", 0), 0u) << md.substr(0, 80);
  for (const char* paper : {"technique A", "Curio", "male", "games", "graphics", "Figure 5",
                            "Figure 6", "The paper beside ours", "ReportNumber"})
    EXPECT_EQ(md.find(paper), std::string::npos) << "'" << paper << "' in a lab's report";
  EXPECT_NE(md.find("Two-tailed t tests of the preference for ours over baseline"),
            std::string::npos);
  EXPECT_TRUE(sum.paper_table.empty());
  EXPECT_NE(sum.headline.find("ours vs baseline: "), std::string::npos) << sum.headline;
  EXPECT_NE(sum.headline.find("ours vs lowres: "), std::string::npos) << sum.headline;
  // The correlations are of its own questionnaire's numbers with the preference.
  std::vector<std::string> xs;
  for (const auto& c : r.correlations) xs.push_back(c.x + "~" + c.y);
  EXPECT_EQ(xs, (std::vector<std::string>{"age~preference", "familiarity~preference"}));
  EXPECT_TRUE(r.paper_table.empty());
  EXPECT_FALSE(r.figure5);
}

// The paper's protocol declares the paper's analysis: its sections, one tail toward A.
TEST_F(LabReport, ThePapersPlanBringsThePapersSections) {
  const study::StudyResults r =
      study::AnalyzeStudy(study_fixtures::Synthetic(12, 4, 2, {0.5, 0.6, 0.7, 0.8}));
  const ReportSummary sum = WriteStudyReport(r, dir_);
  const std::string md = ReadText(dir_ / "report.md");
  EXPECT_EQ(md.rfind("# curio2006\n", 0), 0u);
  EXPECT_NE(md.find("The paper beside ours"), std::string::npos);
  EXPECT_NE(md.find("One-tailed t tests"), std::string::npos);
  EXPECT_FALSE(sum.paper_table.empty());
  bool male = false;
  for (const auto& c : r.correlations) male |= c.x == "male" && c.y == "exp_graphics";
  EXPECT_TRUE(male) << "the paper's indicator correlation, as declared";
}

// Two tails unless declared: the same data tested one-tailed toward its first condition
// gives half the two-tailed p where the effect points that way.
TEST_F(LabReport, TheDeclaredTailsSetTheTests) {
  StudyTables t = LabStudy();
  const study::StudyResults two = study::AnalyzeStudy(t);
  t.plan.tails = "one", t.plan.toward = "ours";
  const study::StudyResults one = study::AnalyzeStudy(t);
  ASSERT_EQ(two.pairs.pairs.size(), one.pairs.pairs.size());
  for (size_t k = 0; k < one.pairs.pairs.size(); ++k) {
    const auto& a = two.pairs.pairs[k].overall.test;
    const auto& b = one.pairs.pairs[k].overall.test;
    if (one.pairs.pairs[k].first != "ours" || !(a.t > 0)) continue;
    EXPECT_NEAR(b.p, a.p / 2, 1e-12) << one.pairs.pairs[k].second;
  }
  EXPECT_EQ(one.pairs.pairs.back().tail, stats::Tail::kTwo) << "baseline vs lowres has no ours";
}

}  // namespace
}  // namespace facestudy::report
