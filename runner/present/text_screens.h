#pragma once
// Instructions, block breaks, pauses and the questionnaire: text screens on a Display
// until a key, with Escape to pause and Escape again to quit.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "runner/present/autopilot.h"
#include "runner/present/display.h"
#include "runner/present/pacer.h"
#include "runner/present/text_renderer.h"
#include "runner/protocol/protocol.h"

namespace facestudy::present {

class TextScreens {
 public:
  TextScreens(Display& display, Pacer& pacer, const TextRenderer& text, const double background[3],
              Autopilot autopilot)
      : display_(display),
        pacer_(pacer),
        text_(text),
        bg_(background),
        autopilot_(std::move(autopilot)) {}

  // Shows `text` until the next swap; returns that swap's time.
  Clock::time_point Show(const std::string& text);
  // Shows `text` until a key of `accepted` (any key when empty) and returns its name;
  // Escape pauses, and Escape again returns "ESCAPE". `item` names a question for the
  // autopilot ("" for instructions).
  std::string Ask(const std::string& text, const std::vector<std::string>& accepted,
                  const std::string& item);
  // A number typed with the digit keys (at most 4 digits), Backspace to correct, Enter to
  // end.
  std::string AskNumber(const std::string& prompt, const std::string& item);
  // A text typed with letters, digits and spaces (IsTextKey; at most kMaxTextCharacters),
  // Backspace to correct, Enter to end.
  std::string AskText(const std::string& prompt, const std::string& item);

 private:
  // What AskNumber and AskText share: `prompt` and `hint`, then what is typed so far, at
  // most `max_length` characters: digits, or with `text` the characters IsTextKey takes.
  // Enter ends a typed answer that is not empty; the display closed returns what is typed.
  std::string AskTyped(const std::string& prompt, const std::string& hint, const std::string& item,
                       size_t max_length, bool text);
  // One poll for a key; a pending autopilot key is pressed once `delay` after `shown` has
  // passed. "" for none yet.
  input::KeyEvent PollKey(const std::vector<std::string>& accepted, std::string& auto_key,
                          double delay, Clock::time_point shown);
  void Hold();  // redraws the text screen for one more refresh

  Display& display_;
  Pacer& pacer_;
  const TextRenderer& text_;
  const double* bg_;
  Autopilot autopilot_;
};

// A questionnaire (choice and scale items by digit keys, a scale's points with their
// labels; number items typed, the prompt with their range and unit; text items typed: the
// keys of questionnaire_keys.h): item id -> answer. Stops early, keeping what was
// answered, at Escape twice.
std::map<std::string, std::string> RunQuestionnaire(
    TextScreens& screens, const std::vector<protocol::QuestionnaireItem>& items);

}  // namespace facestudy::present
