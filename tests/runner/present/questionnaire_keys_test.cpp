// The key that gives an answer on a questionnaire screen, and the characters a text
// item's screen takes.
#include "runner/present/questionnaire_keys.h"

#include <gtest/gtest.h>

namespace facestudy::present {
namespace {

protocol::QuestionnaireItem Item(const std::string& type, std::vector<std::string> options = {}) {
  protocol::QuestionnaireItem q;
  q.id = "q", q.type = type, q.options = std::move(options);
  return q;
}

TEST(QuestionnaireKey, AChoiceByItsPlaceAmongTheOptions) {
  EXPECT_EQ(QuestionnaireKey(Item("choice", {"female", "male", "other"}), "male"), "2");
  EXPECT_EQ(QuestionnaireKey(Item("choice", {"male", "female", "other"}), "male"), "1");
  EXPECT_EQ(QuestionnaireKey(Item("choice", {"female", "male", "other"}), "other"), "3");
  EXPECT_EQ(QuestionnaireKey(Item("choice", {"female", "male"}), "diverse"), "");
}

TEST(QuestionnaireKey, AScaleByItsValueAndANumberTyped) {
  EXPECT_EQ(QuestionnaireKey(Item("scale"), "4"), "4");
  EXPECT_EQ(QuestionnaireKey(Item("scale"), "6"), "");
  EXPECT_EQ(QuestionnaireKey(Item("number"), "27"), "27");
  EXPECT_EQ(QuestionnaireKey(Item("number"), "12345"), "");  // the screen takes 4 digits
  EXPECT_EQ(QuestionnaireKey(Item("number"), "2x"), "");
  EXPECT_EQ(QuestionnaireKey(Item("number"), ""), "");
}

TEST(QuestionnaireKey, AScaleOfItsOwnPointsByThePointsPlace) {
  protocol::QuestionnaireItem likert = Item("scale");
  likert.minimum = -2, likert.maximum = 2;
  EXPECT_EQ(QuestionnaireKey(likert, "-2"), "1");
  EXPECT_EQ(QuestionnaireKey(likert, "0"), "3");
  EXPECT_EQ(QuestionnaireKey(likert, "2"), "5");
  EXPECT_EQ(QuestionnaireKey(likert, "3"), "");
}

TEST(QuestionnaireKey, ATextTypedAsItIsWithLettersDigitsAndSpaces) {
  EXPECT_EQ(QuestionnaireKey(Item("text"), "simulated"), "simulated");
  EXPECT_EQ(QuestionnaireKey(Item("text"), "Room 4 B"), "Room 4 B");
  EXPECT_EQ(QuestionnaireKey(Item("text"), std::string(kMaxTextCharacters, 'a')),
            std::string(kMaxTextCharacters, 'a'));
  EXPECT_EQ(QuestionnaireKey(Item("text"), std::string(kMaxTextCharacters + 1, 'a')), "");
  EXPECT_EQ(QuestionnaireKey(Item("text"), "a-b"), "");  // no key types '-'
  EXPECT_EQ(QuestionnaireKey(Item("text"), ""), "");
  EXPECT_TRUE(IsTextKey('z') && IsTextKey('Q') && IsTextKey('7') && IsTextKey(' '));
  EXPECT_FALSE(IsTextKey('\n') || IsTextKey('/') || IsTextKey(0xe9));
}

TEST(QuestionnaireKey, OnlyTheNineDigitKeys) {
  std::vector<std::string> ten;
  for (int i = 1; i <= 10; ++i) ten.push_back("o" + std::to_string(i));
  EXPECT_EQ(QuestionnaireKey(Item("choice", ten), "o9"), "9");
  EXPECT_EQ(QuestionnaireKey(Item("choice", ten), "o10"), "");
}

}  // namespace
}  // namespace facestudy::present
