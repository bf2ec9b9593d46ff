#include "runner/present/questionnaire_keys.h"

#include <algorithm>
#include <vector>

namespace facestudy::present {

std::string OptionKey(size_t i) {
  return std::to_string(i + 1);
}

std::string QuestionnaireKey(const protocol::QuestionnaireItem& item, const std::string& answer) {
  if (item.type == "number") {
    const bool digits =
        !answer.empty() && answer.size() <= kMaxNumberDigits &&
        std::all_of(answer.begin(), answer.end(), [](char c) { return c >= '0' && c <= '9'; });
    return digits ? answer : std::string();
  }
  if (item.type == "text") {
    const bool typed = !answer.empty() && answer.size() <= kMaxTextCharacters &&
                       std::all_of(answer.begin(), answer.end(),
                                   [](char c) { return IsTextKey(static_cast<unsigned char>(c)); });
    return typed ? answer : std::string();
  }
  const std::vector<std::string> options = item.choices();
  for (size_t i = 0; i < options.size() && i < kMaxOptionKeys; ++i)
    if (options[i] == answer) return OptionKey(i);
  return "";
}

}  // namespace facestudy::present
