#pragma once
// The presenter's autopilot: a simulated participant pressing the keys (for tests, demos
// and `simulate --visual`). The presenter asks it at each screen that waits for a key;
// what it answers comes from elsewhere (runner/present/simulated_session.h ties it to the
// observer model). Not here: the key handling itself (trial_loop.h, text_screens.h).

#include <functional>
#include <string>

namespace facestudy::present {

// The screens that wait for a simulated key.
enum class ScreenKind {
  kInstructions,     // a text screen: instructions, a block break, the end text, a pause
  kTrial,            // a trial: the pair (or XAB triple) playing, its first question asked
  kCatchTrial,       // a catch trial (its right answer on the `a_left` side), as kTrial
  kFurtherQuestion,  // the same trial's clips playing on, a later question of it asked
  kQuestion,         // a questionnaire item
};

// What the simulated participant presses: a key name as input::KeyEvent has them ("LEFT",
// "SPACE", "2"; for a number or text question the characters to type, Enter follows),
// `delay_s` seconds after the screen first shows.
struct AutopilotKey {
  std::string key;
  double delay_s = 0;
};

// Called at each screen of kind `kind` with, for a trial and its further questions, whether
// A is on the left, and `item`: the trial's expression (kTrial), the further question's id
// (kFurtherQuestion, asked of the trial last shown), the questionnaire item's id
// (kQuestion), "" for a text screen.
using Autopilot =
    std::function<AutopilotKey(ScreenKind kind, bool a_left, const std::string& item)>;

}  // namespace facestudy::present
