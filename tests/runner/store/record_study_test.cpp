// The questionnaire a study was run with, kept in its store: every declared key recorded
// and read back, an item of the paper's kind recorded as before, and an older store's
// items read with the defaults.
#include "runner/store/record_study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "facestudy/common/input_error.h"
#include "runner/store/study_store.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {

using RecordStudyTest = test::TempDir;

TEST_F(RecordStudyTest, TheQuestionnaireIsReadBackAsDeclared) {
  protocol::Protocol p = test::ResolvedWithStandIns(Write("p.toml", test::kProtocol));
  protocol::QuestionnaireItem age, familiarity, remarks, hand;
  age.id = "age", age.prompt = "Age", age.type = "number";
  age.unit = "years", age.minimum = 18, age.maximum = 99.5;
  familiarity.id = "familiarity", familiarity.type = "scale";
  familiarity.minimum = 0, familiarity.maximum = 4, familiarity.labels = {"never", "daily"};
  remarks.id = "remarks", remarks.type = "text";
  hand.id = "hand", hand.options = {"left", "right"};
  p.questionnaire = {age, familiarity, remarks, hand};
  {
    store::StudyStore s(dir_ / "study");
    store::RecordDesign(s, p);
  }
  const store::StudyStore s(dir_ / "study", store::Access::kRead);
  const std::vector<protocol::QuestionnaireItem> got = store::RecordedQuestionnaire(s);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0].prompt, "Age");
  EXPECT_EQ(got[0].unit, "years");
  EXPECT_EQ(got[0].minimum, 18);
  EXPECT_EQ(got[0].maximum, 99.5);
  EXPECT_EQ(got[1].type, "scale");
  EXPECT_EQ(got[1].choices(), (std::vector<std::string>{"0", "1", "2", "3", "4"}));
  EXPECT_EQ(got[1].labels, (std::vector<std::string>{"never", "daily"}));
  EXPECT_EQ(got[2].type, "text");
  EXPECT_TRUE(std::isnan(got[2].minimum) && std::isnan(got[2].maximum));
  EXPECT_EQ(got[3].options, (std::vector<std::string>{"left", "right"}));
  EXPECT_TRUE(got[3].labels.empty() && got[3].unit.empty());
}

TEST_F(RecordStudyTest, AnItemThatDeclaresNoneOfTheNewKeysIsRecordedAsBefore) {
  protocol::Protocol p = test::ResolvedWithStandIns(Write("p.toml", test::kProtocol));
  protocol::QuestionnaireItem rating;
  rating.id = "exp_games", rating.prompt = "Games", rating.type = "scale";
  p.questionnaire = {rating};
  store::StudyStore s(dir_ / "study");
  store::RecordDesign(s, p);
  EXPECT_EQ(s.StudyValue("questionnaire"),
            R"([{"id":"exp_games","options":[],"prompt":"Games","type":"scale"}])");
}

TEST_F(RecordStudyTest, AnOlderStoresItemsReadWithTheDefaults) {
  {
    store::StudyStore s(dir_ / "study");
    s.SetStudyValue("questionnaire", R"([{"id":"age","prompt":"Age","type":"number","options":[]},)"
                                     R"({"id":"exp","prompt":"Exp","type":"scale","options":[]}])");
  }
  const store::StudyStore s(dir_ / "study", store::Access::kRead);
  const std::vector<protocol::QuestionnaireItem> got = store::RecordedQuestionnaire(s);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].Minimum(), 0);
  EXPECT_EQ(got[0].Maximum(), 1e6);
  EXPECT_TRUE(got[0].unit.empty());
  EXPECT_EQ(got[1].choices(), (std::vector<std::string>{"1", "2", "3", "4", "5"}));
  EXPECT_TRUE(got[1].labels.empty());
}

TEST_F(RecordStudyTest, ADamagedItemIsAnInputErrorNamingTheStore) {
  {
    store::StudyStore s(dir_ / "study");
    s.SetStudyValue("questionnaire",
                    R"([{"id":"age","prompt":"Age","type":"number","options":[],"minimum":"x"}])");
  }
  const store::StudyStore s(dir_ / "study", store::Access::kRead);
  try {
    store::RecordedQuestionnaire(s);
    ADD_FAILURE() << "a minimum of text was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the recorded questionnaire is damaged"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace facestudy
