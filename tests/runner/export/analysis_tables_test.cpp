// The analysis tables (runner/export/analysis_tables.h): Figure 5's item chosen by the
// stimulus set's head speeds, whatever the items are called; the set's figure, covariates
// and conditions added to tables read from files; a study folder or missing input refused.
#include "runner/export/analysis_tables.h"

#include <gtest/gtest.h>

#include <cmath>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/study_tables.h"
#include "runner/store/study_store.h"
#include "tests/runner/temp_dir.h"

namespace facestudy::exporting {
namespace {

namespace fs = std::filesystem;

formats::ManifestExpression Item(const std::string& name, double speed, bool weights = true) {
  formats::ManifestExpression e;
  e.name = name, e.head_speed_mm_s = speed;
  e.movies = {{"A", name + "_A.mp4"}, {"B", name + "_B.mp4"}};
  if (weights) e.weights = {{"A", name + "_A.csv"}, {"B", name + "_B.csv"}};
  return e;
}

TEST(AnalysisTablesTest, Figure5ShowsTheItemWhoseHeadMovesLeast) {
  formats::StimulusManifest m;
  m.expressions = {Item("Nod", 19.0), Item("Still", 3.1), Item("Sad", 5.0)};
  EXPECT_EQ(Figure5Item(m), "Still");
  // An item without weights of both techniques cannot be drawn, however slow.
  m.expressions.push_back(Item("Unsolved", 0.5, false));
  m.expressions.push_back(Item("OnlyA", 0.5));
  m.expressions.back().weights.erase("B");
  EXPECT_EQ(Figure5Item(m), "Still");
  // An unknown speed comes after every known one; a tie goes to the first listed.
  m.expressions.insert(m.expressions.begin(), Item("Unknown", std::nan("")));
  m.expressions.push_back(Item("AlsoStill", 3.1));
  EXPECT_EQ(Figure5Item(m), "Still");
  m.expressions = {Item("Unknown", std::nan("")), Item("Later", std::nan(""))};
  EXPECT_EQ(Figure5Item(m), "Unknown");
  m.expressions = {Item("Unsolved", 1.0, false)};
  EXPECT_EQ(Figure5Item(m), "");
}

class AnalysisTablesFileTest : public test::TempDir {
 protected:
  std::string ErrorOf(const AnalysisInputs& in) {
    try {
      AnalysisTables(in);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(AnalysisTablesFileTest, AManifestAddsItsFigureCovariatesAndConditions) {
  formats::StimulusManifest m;
  m.conditions = {"B", "A"};
  m.expressions = {Item("Fast", 20.0), Item("Slow", 2.0)};
  m.expressions[0].covariates = {{"contrast", 0.25}};
  formats::WriteStimulusManifest(m, dir_ / "manifest.json");
  for (const char* item : {"Fast", "Slow"})
    for (const char* c : {"A", "B"})
      Write(std::string(item) + "_" + c + ".csv",
            "frame,time_s,AU12,residual_mm\n0,0,0.1,0.5\n1,0.5,0.75,0.5\n");
  formats::WriteTrials({{"P1", "Fast", 1, 1, true, true, 1}, {"P1", "Slow", 1, 2, false, true, 0}},
                       dir_ / "trials.csv");
  AnalysisInputs in;
  in.trials = dir_ / "trials.csv", in.metrics = dir_ / "manifest.json";
  const study::StudyTables t = AnalysisTables(in);
  ASSERT_EQ(t.trials.size(), 2u);
  ASSERT_EQ(t.metrics.size(), 2u);
  EXPECT_EQ(t.metrics[1].head_speed_mm_s, 2.0);
  ASSERT_TRUE(t.figure5);
  EXPECT_EQ(t.figure5->expression, "Slow");
  EXPECT_EQ(t.figure5->time_s, (std::vector<double>{0, 0.5}));
  EXPECT_EQ(t.figure5->labels_a, (std::vector<std::string>{"AU12"}));
  EXPECT_EQ(t.figure5->a, (std::vector<std::vector<double>>{{0.1, 0.75}}));
  EXPECT_EQ(t.conditions, (std::vector<std::string>{"B", "A"}));
  EXPECT_EQ(t.covariates.item.at("contrast").at("Fast"), 0.25);

  // A metrics CSV is no stimulus set: the tables stay without figure and conditions.
  in.metrics = Write("metrics.csv",
                     "expression,duration_s,head_speed_mm_s,mesh_difference_mm\nFast,3,20,1\n");
  const study::StudyTables plain = AnalysisTables(in);
  EXPECT_FALSE(plain.figure5);
  EXPECT_TRUE(plain.conditions.empty());
  EXPECT_EQ(plain.metrics.size(), 1u);

  // A study's store: the set it names adds the same.
  store::StudyStore s(dir_ / "study");
  s.SetStudyValue("stimuli", dir_.string());
  const study::StudyTables st = AnalysisTables(s);
  EXPECT_TRUE(st.trials.empty());
  EXPECT_EQ(st.metrics.size(), 2u);
  ASSERT_TRUE(st.figure5);
  EXPECT_EQ(st.figure5->expression, "Slow");
  EXPECT_EQ(st.conditions, (std::vector<std::string>{"B", "A"}));
}

TEST_F(AnalysisTablesFileTest, MissingOrWrongInputsAreRefused) {
  EXPECT_EQ(ErrorOf({}), "analyze: needs `trials` FILE (or `study` DIR)");
  AnalysisInputs in;
  in.study = Write("study.sqlite", "");
  EXPECT_EQ(ErrorOf(in), in.study.string() + ": " + store::kStudyIsAFolder);
  in.study = dir_ / "empty";
  fs::create_directories(in.study);
  EXPECT_EQ(ErrorOf(in), in.study.string() + ": has no study.sqlite");
  { store::StudyStore s(dir_ / "new"); }
  in.study = dir_ / "new";
  EXPECT_EQ(ErrorOf(in), in.study.string() + ": has no recorded trials yet");
}

}  // namespace
}  // namespace facestudy::exporting
