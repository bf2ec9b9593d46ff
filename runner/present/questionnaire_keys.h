#pragma once
// The keys of the questionnaire's screens (text_screens.h shows them): option i of a
// choice or scale item is the digit key i + 1 (at most nine options take a key), and a
// number item is typed, at most four digits. Here once, for the screens and for the
// simulated participant who must press the key of its answer.

#include <cstddef>
#include <string>

#include "runner/protocol/protocol.h"

namespace facestudy::present {

inline constexpr size_t kMaxOptionKeys = 9;    // the digit keys 1-9
inline constexpr size_t kMaxNumberDigits = 4;  // a number item's longest answer

// The digit key of an item's option `i` (from 0, below kMaxOptionKeys): "1" to "9".
std::string OptionKey(size_t i);

// The key that gives `answer` on the screen of questionnaire item `item`: for a number
// item the answer itself when it is 1 to 4 digits; for a choice or scale item the digit of
// the answer's place among item.choices() ("1" for the first, at most "9"). "" when no key
// gives it.
std::string QuestionnaireKey(const protocol::QuestionnaireItem& item, const std::string& answer);

}  // namespace facestudy::present
