#include "runner/present/text_screens.h"

#include <algorithm>

#include "runner/present/questionnaire_keys.h"
#include "runner/session/session.h"

namespace facestudy::present {

namespace {
Clock::duration Duration(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}
}  // namespace

Clock::time_point TextScreens::Show(const std::string& text) {
  display_.UploadText(text_.Render(text, bg_));
  display_.Draw(false, true, 0);
  return pacer_.Swap().time;
}

void TextScreens::Hold() {
  display_.Draw(false, true, 0);
  pacer_.Swap();
}

input::KeyEvent TextScreens::PollKey(const std::vector<std::string>& accepted,
                                     std::string& auto_key, double delay, Clock::time_point shown) {
  display_.Poll();
  if (display_.Closed()) return {"ESCAPE", Clock::now()};
  input::InputQueue& in = display_.input();
  if (!auto_key.empty() && Clock::now() >= shown + Duration(delay)) {
    in.keys.push_back({auto_key, Clock::now()});
    auto_key.clear();
  }
  while (!in.keys.empty()) {
    const input::KeyEvent k = in.keys.front();
    in.keys.pop_front();
    if (k.key == "ESCAPE") return k;
    if (accepted.empty() || std::find(accepted.begin(), accepted.end(), k.key) != accepted.end())
      return k;
  }
  return {"", {}};
}

std::string TextScreens::Ask(const std::string& text, const std::vector<std::string>& accepted,
                             const std::string& item) {
  auto shown = Show(text);
  double delay = 0;
  std::string auto_key;
  if (autopilot_) {
    const AutopilotKey a =
        autopilot_(item.empty() ? ScreenKind::kInstructions : ScreenKind::kQuestion, false, item);
    auto_key = a.key, delay = a.delay_s;
  }
  while (true) {
    const input::KeyEvent k = PollKey(accepted, auto_key, delay, shown);
    if (k.key.empty()) {
      Hold();
      continue;
    }
    if (k.key != "ESCAPE") return k.key;
    shown = Show(session::kScreenPauseText);
    std::string none;
    input::KeyEvent again{"", {}};
    while (again.key.empty()) {
      again = PollKey({}, none, 0, shown);
      Hold();
    }
    if (again.key == "ESCAPE") return "ESCAPE";
    shown = Show(text);
  }
}

std::string TextScreens::AskNumber(const std::string& prompt, const std::string& item) {
  return AskTyped(prompt, "\n\n(type the number, then Enter)\n\n", item, kMaxNumberDigits, false);
}

std::string TextScreens::AskText(const std::string& prompt, const std::string& item) {
  return AskTyped(prompt, "\n\n(type the answer: letters, digits and spaces, then Enter)\n\n", item,
                  kMaxTextCharacters, true);
}

std::string TextScreens::AskTyped(const std::string& prompt, const std::string& hint,
                                  const std::string& item, size_t max_length, bool text) {
  std::string value;
  input::InputQueue& in = display_.input();
  in.chars.clear();
  auto shown = Show(prompt + hint + value);
  double delay = 0;
  std::string typed;
  if (autopilot_) {
    const AutopilotKey a = autopilot_(ScreenKind::kQuestion, false, item);
    typed = a.key, delay = a.delay_s;
  }
  while (true) {
    display_.Poll();
    if (display_.Closed()) return value;
    if (!typed.empty() && Clock::now() >= shown + Duration(delay)) {
      for (char c : typed) in.chars.push_back(static_cast<unsigned char>(c));
      in.keys.push_back({"ENTER", Clock::now()});
      typed.clear();
    }
    bool changed = false, done = false;
    while (!in.chars.empty()) {
      const unsigned c = in.chars.front();
      in.chars.pop_front();
      if (value.size() < max_length && (text ? IsTextKey(c) : c >= '0' && c <= '9'))
        value += static_cast<char>(c), changed = true;
    }
    while (!in.keys.empty()) {
      const std::string k = in.keys.front().key;
      in.keys.pop_front();
      if (k == "ENTER" && !value.empty()) done = true;
      if (k == "BACKSPACE" && !value.empty()) value.pop_back(), changed = true;
    }
    if (done) return value;
    if (changed)
      shown = Show(prompt + hint + value);
    else
      Hold();
  }
}

namespace {

// A choice or scale item's screen: the prompt, then each answer with its digit key (a
// scale whose points are its keys, 1 to 9, shows the points alone), one a line where a
// scale has labels.
std::string ChoicePrompt(const protocol::QuestionnaireItem& q, std::vector<std::string>& keys) {
  const std::vector<std::string> choices = q.choices();
  bool points_are_keys = q.type == "scale";
  for (size_t i = 0; i < choices.size(); ++i) points_are_keys &= choices[i] == OptionKey(i);
  const std::string gap = q.labels.empty() ? "   " : "\n";
  std::string prompt = q.prompt + "\n\n";
  for (size_t i = 0; i < choices.size() && i < kMaxOptionKeys; ++i) {
    prompt += (points_are_keys ? "" : OptionKey(i) + " = ") + q.ChoiceText(i) + gap;
    keys.push_back(OptionKey(i));
  }
  return prompt;
}

}  // namespace

std::map<std::string, std::string> RunQuestionnaire(
    TextScreens& screens, const std::vector<protocol::QuestionnaireItem>& items) {
  std::map<std::string, std::string> answers;
  for (const auto& q : items) {
    if (q.type == "number") {
      const std::string range = q.RangeText();
      answers[q.id] =
          screens.AskNumber(range.empty() ? q.prompt : q.prompt + " (" + range + ")", q.id);
      continue;
    }
    if (q.type == "text") {
      answers[q.id] = screens.AskText(q.prompt, q.id);
      continue;
    }
    const std::vector<std::string> options = q.choices();
    std::vector<std::string> keys;
    const std::string prompt = ChoicePrompt(q, keys);
    const std::string k = screens.Ask(prompt, keys, q.id);
    if (k == "ESCAPE") break;
    answers[q.id] = options[static_cast<size_t>(k[0] - '1')];
  }
  return answers;
}

}  // namespace facestudy::present
