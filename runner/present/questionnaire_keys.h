#pragma once
// The keys of the questionnaire's screens (text_screens.h shows them): option i of a
// choice or scale item is the digit key i + 1 (at most nine options take a key), a
// number item is typed, at most four digits, and a text item is typed, letters, digits and
// spaces. Here once, for the screens and for the simulated participant who must press the
// key of its answer.

#include <cstddef>
#include <string>

#include "facestudy/formats/questionnaire.h"
#include "runner/protocol/protocol.h"

namespace facestudy::present {

inline constexpr size_t kMaxOptionKeys = 9;    // the digit keys 1-9
inline constexpr size_t kMaxNumberDigits = 4;  // a number item's longest answer
// A text item's longest answer on the screen (the store's limit, formats::kMaxTextAnswer).
inline constexpr size_t kMaxTextCharacters = formats::kMaxTextAnswer;

// Whether a text item's screen takes character `c` (a Unicode code point): the ASCII
// letters, digits and the space.
inline bool IsTextKey(unsigned c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == ' ';
}

// The digit key of an item's option `i` (from 0, below kMaxOptionKeys): "1" to "9".
std::string OptionKey(size_t i);

// The key that gives `answer` on the screen of questionnaire item `item`: for a number
// item the answer itself when it is 1 to 4 digits; for a text item the answer itself when
// it is 1 to kMaxTextCharacters characters that IsTextKey takes (the simulated
// participant types them); for a choice or scale item the digit of the answer's place
// among item.choices() ("1" for the first, at most "9"). "" when no key gives it.
std::string QuestionnaireKey(const protocol::QuestionnaireItem& item, const std::string& answer);

}  // namespace facestudy::present
