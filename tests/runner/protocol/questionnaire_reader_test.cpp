// The protocol's [[questionnaire]] as declared: every item type read with its keys, the
// paper's items as before, and each bad declaration refused at the line of its key.
#include "runner/protocol/questionnaire_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "facestudy/common/input_error.h"
#include "runner/protocol/protocol.h"
#include "tests/runner/temp_dir.h"

namespace facestudy::protocol {
namespace {

using QuestionnaireFile = test::TempDir;

// The line (from 1) of the first `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

TEST_F(QuestionnaireFile, EveryTypeIsReadWithItsKeys) {
  const Protocol p = ReadProtocol(Write("p.toml", std::string(test::kProtocol) + R"(
[[questionnaire]]
id = "age"
prompt = "Age"
type = "number"
unit = "years"
minimum = 18
maximum = 99

[[questionnaire]]
id = "familiarity"
type = "scale"
minimum = 0
maximum = 4
labels = ["never", "daily"]

[[questionnaire]]
id = "realism"
type = "scale"
minimum = 1
maximum = 3
labels = ["low", "", "high"]

[[questionnaire]]
id = "remarks"
type = "text"

[[questionnaire]]
id = "hand"
options = ["left", "right"]
)"));
  ASSERT_EQ(p.questionnaire.size(), 5u);
  const QuestionnaireItem& age = p.questionnaire[0];
  EXPECT_EQ(age.type, "number");
  EXPECT_EQ(age.unit, "years");
  EXPECT_EQ(age.minimum, 18);
  EXPECT_EQ(age.maximum, 99);
  const QuestionnaireItem& familiarity = p.questionnaire[1];
  EXPECT_EQ(familiarity.prompt, "familiarity");  // the id where no prompt is given
  EXPECT_EQ(familiarity.choices(), (std::vector<std::string>{"0", "1", "2", "3", "4"}));
  EXPECT_EQ(familiarity.ChoiceText(4), "4 - daily");
  EXPECT_EQ(p.questionnaire[2].labels, (std::vector<std::string>{"low", "", "high"}));
  EXPECT_EQ(p.questionnaire[3].type, "text");
  EXPECT_EQ(p.questionnaire[4].type, "choice");
  EXPECT_EQ(p.questionnaire[4].options, (std::vector<std::string>{"left", "right"}));
}

TEST_F(QuestionnaireFile, ThePapersItemsReadAsBefore) {
  const Protocol p =
      ReadProtocol(std::filesystem::path(FACESTUDY_SOURCE_DIR) / "protocols" / "curio2006.toml");
  ASSERT_EQ(p.questionnaire.size(), 6u);
  EXPECT_EQ(p.questionnaire[0].options, (std::vector<std::string>{"female", "male", "other"}));
  const QuestionnaireItem& age = p.questionnaire[1];
  EXPECT_EQ(age.type, "number");
  EXPECT_TRUE(std::isnan(age.minimum) && std::isnan(age.maximum) && age.unit.empty());
  EXPECT_EQ(age.CheckAnswer("1000000"), "");
  for (size_t k = 2; k < 6; ++k) {  // the ratings: a scale without bounds is 1 to 5
    EXPECT_EQ(p.questionnaire[k].type, "scale");
    EXPECT_EQ(p.questionnaire[k].choices(), (std::vector<std::string>{"1", "2", "3", "4", "5"}));
    EXPECT_TRUE(p.questionnaire[k].labels.empty());
  }
}

TEST_F(QuestionnaireFile, EachBadDeclarationIsRefusedAtItsKey) {
  const struct {
    std::string item;    // the [[questionnaire]] table's keys
    std::string at;      // the text on the line the refusal names
    std::string reason;  // in the message
  } cases[] = {
      {"id = \"s\"\ntype = \"scale\"\nminimum = 5\nmaximum = 5\n", "maximum",
       "the minimum of 's' (5) must be below its maximum (5)"},
      {"id = \"s\"\ntype = \"scale\"\nminimum = 6\n", "minimum",
       "the minimum of 's' (6) must be below its maximum (5); the other is its default"},
      {"id = \"n\"\ntype = \"number\"\nminimum = 10\nmaximum = 2.5\n", "maximum",
       "the minimum of 'n' (10) must be below its maximum (2.5)"},
      {"id = \"s\"\ntype = \"scale\"\nminimum = 0\nmaximum = 10\n", "maximum",
       "scale 's' of 0 to 10 has 11 points; at most 9"},
      {"id = \"s\"\ntype = \"scale\"\nminimum = 1.5\nmaximum = 5\n", "minimum",
       "minimum 1.5 of scale 's' must be a whole number"},
      {"id = \"s\"\ntype = \"scale\"\nlabels = [\"a\", \"b\", \"c\"]\n", "labels",
       "3 labels for scale 's' of 5 points (1 to 5): give 2 (its ends) or 5 (one per point)"},
      {"id = \"s\"\ntype = \"scale\"\nlabels = [\"a\"]\n", "labels", "1 labels for scale 's'"},
      {"id = \"n\"\ntype = \"number\"\noptions = [\"a\"]\n", "options",
       "'options' is for a choice item, and 'n' is a number item"},
      {"id = \"s\"\ntype = \"scale\"\nunit = \"points\"\n", "unit",
       "'unit' is for a number item, and 's' is a scale item"},
      {"id = \"c\"\noptions = [\"a\"]\nunit = \"points\"\n", "unit",
       "'unit' is for a number item, and 'c' is a choice item"},
      {"id = \"t\"\ntype = \"text\"\nmaximum = 3\n", "maximum",
       "'maximum' is for a number or scale item, and 't' is a text item"},
      {"id = \"n\"\ntype = \"number\"\nlabels = [\"a\", \"b\"]\n", "labels",
       "'labels' is for a scale item, and 'n' is a number item"},
      {"id = \"c\"\noptions = [\n  \"a\",\n  \"b\",\n  \"a\",  # again\n]\n", "# again",
       "option 'a' of 'c' is listed twice"},
      {"id = \"c\"\noptions = [\"a\", 3]\n", "options", "options must be strings"},
      {"id = \"c\"\noptions = [\"\"]\n", "options", "options '' must be 1 to 64 characters"},
      {"id = \"c\"\ntype = \"slider\"\n", "type",
       "type 'slider' is not known: type must be choice, number, scale or text"},
      {"id = \"c\"\n", "id = \"c\"", "a choice item needs options"},
      {"id = \"n\"\ntype = \"number\"\nmaximum = inf\n", "maximum", "maximum must be a finite"},
  };
  for (const auto& c : cases) {
    const std::string text = std::string(test::kProtocol) + "\n[[questionnaire]]\n" + c.item;
    const int want = LineOf(text, c.at);
    try {
      ReadProtocol(Write("p.toml", text));
      ADD_FAILURE() << "accepted:\n" << c.item;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), want) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.reason), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("p.toml"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace facestudy::protocol
