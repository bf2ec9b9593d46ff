// A questionnaire item's answers: its choices, what the screen shows of each, which answers
// it takes and the value of a numeric one.
#include "facestudy/formats/questionnaire.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace facestudy::formats {
namespace {

QuestionnaireItem Item(const std::string& type) {
  QuestionnaireItem q;
  q.id = "q", q.type = type;
  return q;
}

TEST(QuestionnaireItem, ChoicesAreTheOptionsOrTheScalesPoints) {
  QuestionnaireItem gender = Item("choice");
  gender.options = {"female", "male", "other"};
  EXPECT_EQ(gender.choices(), gender.options);
  // The paper's scale: no bounds declared, 1 to 5.
  EXPECT_EQ(Item("scale").choices(), (std::vector<std::string>{"1", "2", "3", "4", "5"}));
  QuestionnaireItem likert = Item("scale");
  likert.minimum = -3, likert.maximum = 3;
  EXPECT_EQ(likert.choices(), (std::vector<std::string>{"-3", "-2", "-1", "0", "1", "2", "3"}));
  EXPECT_TRUE(Item("number").choices().empty());
  EXPECT_TRUE(Item("text").choices().empty());
}

TEST(QuestionnaireItem, ChoiceTextIsThePointWithItsLabel) {
  QuestionnaireItem ends = Item("scale");
  ends.minimum = 0, ends.maximum = 4;
  ends.labels = {"never", "daily"};
  EXPECT_EQ(ends.ChoiceText(0), "0 - never");
  EXPECT_EQ(ends.ChoiceText(2), "2");
  EXPECT_EQ(ends.ChoiceText(4), "4 - daily");
  EXPECT_EQ(ends.ChoiceLabel(4), "daily");
  EXPECT_EQ(ends.ChoiceLabel(1), "");
  EXPECT_EQ(ends.ChoiceText(5), "");  // past the end
  QuestionnaireItem each = Item("scale");
  each.minimum = 1, each.maximum = 3;
  each.labels = {"low", "", "high"};  // a point may go without one
  EXPECT_EQ(each.ChoiceText(0), "1 - low");
  EXPECT_EQ(each.ChoiceText(1), "2");
  EXPECT_EQ(each.ChoiceText(2), "3 - high");
  EXPECT_EQ(Item("scale").ChoiceText(3), "4");  // no labels: the points
  QuestionnaireItem hand = Item("choice");
  hand.options = {"left", "right"};
  EXPECT_EQ(hand.ChoiceText(1), "right");
  EXPECT_EQ(hand.ChoiceLabel(1), "right");
}

TEST(QuestionnaireItem, RangeTextSaysOnlyWhatANumberDeclares) {
  QuestionnaireItem age = Item("number");
  EXPECT_EQ(age.RangeText(), "");
  age.unit = "years";
  EXPECT_EQ(age.RangeText(), "years");
  age.minimum = 18, age.maximum = 99;
  EXPECT_EQ(age.RangeText(), "18 to 99 years");
  age.unit.clear(), age.maximum = NAN;
  EXPECT_EQ(age.RangeText(), "18 to 1000000");  // the default maximum, never "1e+06"
  EXPECT_EQ(Item("scale").RangeText(), "");
}

TEST(QuestionnaireItem, CheckAnswerTakesWhatTheItemDeclares) {
  QuestionnaireItem gender = Item("choice");
  gender.options = {"female", "male"};
  EXPECT_EQ(gender.CheckAnswer("male"), "");
  EXPECT_EQ(gender.CheckAnswer("Male"), "is not one of its options: female, male");

  QuestionnaireItem age = Item("number");
  EXPECT_EQ(age.CheckAnswer("27"), "");
  EXPECT_EQ(age.CheckAnswer("0"), "");
  EXPECT_EQ(age.CheckAnswer("-1"), "must be a number from 0 to 1000000");
  for (const char* bad : {"", "3x", " 27", "0x1b", "inf", "nan", "1e7"})
    EXPECT_NE(age.CheckAnswer(bad), "") << bad;
  age.minimum = 18, age.maximum = 99, age.unit = "years";
  EXPECT_EQ(age.CheckAnswer("18"), "");
  EXPECT_EQ(age.CheckAnswer("99"), "");
  EXPECT_EQ(age.CheckAnswer("17"), "must be a number from 18 to 99 years");
  EXPECT_EQ(age.CheckAnswer("99.5"), "must be a number from 18 to 99 years");

  QuestionnaireItem scale = Item("scale");
  scale.minimum = 0, scale.maximum = 2;
  EXPECT_EQ(scale.CheckAnswer("0"), "");
  EXPECT_EQ(scale.CheckAnswer("3"), "is not one of its options: 0, 1, 2");
  EXPECT_EQ(scale.CheckAnswer("1.0"), "is not one of its options: 0, 1, 2");  // as stored

  const QuestionnaireItem text = Item("text");
  EXPECT_EQ(text.CheckAnswer("no remarks"), "");
  EXPECT_EQ(text.CheckAnswer("M\xc3\xbcller"), "");  // UTF-8 from the page
  EXPECT_EQ(text.CheckAnswer(std::string(kMaxTextAnswer, 'a')), "");
  EXPECT_EQ(text.CheckAnswer(std::string(kMaxTextAnswer + 1, 'a')), "is longer than 64 characters");
  EXPECT_NE(text.CheckAnswer("a\tb"), "");
}

TEST(QuestionnaireItem, NumericValueOfNumbersAndScalesOnly) {
  EXPECT_EQ(Item("number").NumericValue("27.5"), 27.5);
  EXPECT_EQ(Item("scale").NumericValue("4"), 4.0);
  EXPECT_EQ(Item("number").NumericValue("x"), std::nullopt);
  EXPECT_EQ(Item("number").NumericValue(""), std::nullopt);
  QuestionnaireItem hand = Item("choice");
  hand.options = {"1", "2"};
  EXPECT_EQ(hand.NumericValue("1"), std::nullopt);  // a choice's options are names
  EXPECT_EQ(Item("text").NumericValue("3"), std::nullopt);
  EXPECT_TRUE(Item("scale").numeric());
  EXPECT_FALSE(Item("text").numeric());
}

}  // namespace
}  // namespace facestudy::formats
