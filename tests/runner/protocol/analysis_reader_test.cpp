// The protocol's [analysis] table: the plan a study declares before it runs, read with
// its defaults, checked against the questionnaire and the set, and each bad declaration
// refused at its line.
#include "runner/protocol/analysis_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "facestudy/common/input_error.h"
#include "runner/protocol/protocol.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {

using AnalysisFile = test::TempDir;

// kProtocol (11 lines) with a questionnaire on lines 13-25, and [analysis] on line 26,
// its keys from line 27.
const std::string kQuestionnaire =
    "\n[[questionnaire]]\nid = \"gender\"\noptions = [\"female\", \"male\"]\n"
    "[[questionnaire]]\nid = \"age\"\ntype = \"number\"\n"
    "[[questionnaire]]\nid = \"familiarity\"\ntype = \"scale\"\n"
    "[[questionnaire]]\nid = \"comment\"\ntype = \"text\"\n";

std::string WithAnalysis(const std::string& keys) {
  return std::string(test::kProtocol) + kQuestionnaire + "\n[analysis]\n" + keys;
}

TEST_F(AnalysisFile, WithoutTheTableThePlanIsTwoTailedHolmAndWhatTheDataAllows) {
  const protocol::Protocol p = protocol::ReadProtocol(Write("p.toml", test::kProtocol));
  const study::AnalysisPlan& a = p.analysis;
  EXPECT_TRUE(a.declared);
  EXPECT_EQ(a.study_name, "t");
  EXPECT_EQ(a.tails, "two");
  EXPECT_EQ(a.toward, "");
  EXPECT_EQ(a.correction, "holm");
  EXPECT_FALSE(a.correlations.has_value());
  EXPECT_FALSE(a.paper);
}

TEST_F(AnalysisFile, DeclaredTailsCorrectionAndCorrelationsAreRead) {
  const protocol::Protocol p = protocol::ReadProtocol(
      Write("p.toml", WithAnalysis("tails = \"one\"\ntoward = \"A\"\ncorrection = \"bonferroni\"\n"
                                   "correlations = [\"duration_s\", \"age\",\n"
                                   "  [\"gender=male\", \"familiarity\"]]\n")));
  const study::AnalysisPlan& a = p.analysis;
  EXPECT_EQ(a.tails, "one");
  EXPECT_EQ(a.toward, "A");
  EXPECT_EQ(a.correction, "bonferroni");
  ASSERT_TRUE(a.correlations);
  ASSERT_EQ(a.correlations->size(), 3u);
  EXPECT_EQ((*a.correlations)[1].x, "age");
  EXPECT_EQ((*a.correlations)[1].y, "");
  EXPECT_EQ((*a.correlations)[2].x, "gender=male");
  EXPECT_EQ((*a.correlations)[2].y, "familiarity");
  EXPECT_EQ(a.questionnaire.size(), 4u);
}

TEST_F(AnalysisFile, BadDeclarationsAreRefusedAtTheirLine) {
  const struct {
    std::string text;
    int line;
    const char* needle;
  } cases[] = {
      {WithAnalysis("tails = \"left\"\n"), 27, "tests are \"two\"-tailed or \"one\"-tailed"},
      {WithAnalysis("toward = \"A\"\n"), 27, "toward goes with tails = \"one\""},
      {WithAnalysis("correction = \"fdr\"\n"), 27, "\"holm\", \"bonferroni\" or \"none\""},
      {WithAnalysis("correlations = [[\"age\", \"handedness\"]]\n"), 27,
       "correlations name 'handedness', which the questionnaire does not have"},
      {WithAnalysis("correlations = [\"comment\"]\n"), 27,
       "'comment' is a text item: a correlation takes a number or scale item"},
      {WithAnalysis("correlations = [\"age=30\"]\n"), 27,
       "ITEM=LEVEL is the indicator of a choice item's answer, and 'age' is a number item"},
      {WithAnalysis("correlations = [\"gender=other\"]\n"), 27,
       "'other' is not an option of 'gender'"},
      {WithAnalysis("correlations = [\"age\",\n\"age\"]\n"), 28,
       "the correlation of 'age' is listed twice"},
      {WithAnalysis("correlations = [[\"age\", \"age\"]]\n"), 27,
       "'age' is correlated with itself"},
      {WithAnalysis("correlations = [3]\n"), 27, "a correlation is a name"},
      {WithAnalysis("figure5_item = \"A1\"\n"), 27, "figure5_item goes with paper = true"},
      {WithAnalysis("ranking = true\n"), 27, "unknown key 'ranking' in [analysis]"},
  };
  for (const auto& c : cases) {
    const auto [line, what] = test::ProtocolRefusal(Write("p.toml", c.text));
    EXPECT_EQ(line, c.line) << what;
    EXPECT_NE(what.find(c.needle), std::string::npos) << what;
  }
}

// What only the set can tell: the design's conditions, its covariates and items.
TEST_F(AnalysisFile, TowardCovariatesAndTheFigureItemAreCheckedAgainstTheSet) {
  formats::StimulusManifest m;
  formats::ManifestExpression x;
  x.name = "A1", x.covariates = {{"word_count", 4}};
  m.expressions = {x};
  protocol::Protocol p = protocol::ReadProtocol(
      Write("p.toml", WithAnalysis("tails = \"one\"\ntoward = \"C\"\n"
                                   "correlations = [\"word_count\", \"syllables\"]\n")));
  p.condition_pairs = {{"A", "B"}};
  std::string e;
  try {
    protocol::CheckAnalysisAgainstSet(p, m, "set/manifest.json");
  } catch (const InputError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("toward = \"C\" is no condition of the design over set/manifest.json"),
            std::string::npos)
      << e;
  p.analysis.toward = "B";
  try {
    protocol::CheckAnalysisAgainstSet(p, m, "set/manifest.json");
    e.clear();
  } catch (const InputError& err) {
    e = err.what();
    EXPECT_EQ(err.line(), 29);
  }
  EXPECT_NE(e.find("correlations name 'syllables', which is no questionnaire item, no stimulus "
                   "metric"),
            std::string::npos)
      << e;
  p.analysis.correlations->pop_back();
  EXPECT_NO_THROW(protocol::CheckAnalysisAgainstSet(p, m, "set/manifest.json"));
  p.analysis.paper = true, p.analysis.figure5_item = "Z9";
  EXPECT_THROW(protocol::CheckAnalysisAgainstSet(p, m, "set/manifest.json"), InputError);
}

// A [design] says which conditions and takes every item: [pairs] from_manifest beside it
// says nothing more and is no longer needed.
TEST_F(AnalysisFile, ADesignWithoutPairsTakesEveryItemOfTheSet) {
  const protocol::Protocol p = protocol::ReadProtocol(
      Write("p.toml", "[study]\nname = \"d\"\nblocks = 2\n\n[design]\nkind = \"pairs\"\n"));
  EXPECT_TRUE(p.pairs_from_manifest);
  EXPECT_TRUE(p.design.given);
  EXPECT_THROW(protocol::ReadProtocol(Write("q.toml", "[study]\nname = \"d\"\nblocks = 2\n")),
               InputError);  // neither: no pairs
}

}  // namespace
}  // namespace facestudy
