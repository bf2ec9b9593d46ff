#pragma once
// The rules of a session, written once and without I/O: what comes next (instructions,
// a trial, a block break, the end text, the questionnaire, done), whether an answer is
// recorded, a retry or a refusal, when a trial is shown again, and when a session may
// finish. The lab presenter, the web study and the simulator drive it: they hand in
// events (continue past a text screen, an answer, the questionnaire's answers), store
// what it decides, and show the step it returns. The page in the browser shows the steps
// the server sends, so it holds no rule of its own.
//
//   Begin ─► instructions ─► trial 1 ─► … ─► block break ─► trial k ─► … ─► trial n
//        (start text, or "welcome back" on resume)                             │
//                               done ◄─ questionnaire ◄─ end text (if any) ◄───┘
//
// Escape at a trial: pause ─► the same trial again, or (Escape again) stopped: the session
// ends unfinished and resumes at its first unanswered trial.
//
// An answer that drops refreshes (or, online, loses focus) plans a repeat of its trial
// after the last trial of its block, at most RepeatPolicy::max_repeats times per trial.
// Trials count from 1 in presentation order; a repeat shifts the later ones by one.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runner/protocol/protocol.h"
#include "runner/schedule/schedule.h"

namespace facestudy::session {

// When a trial is shown again: after dropped refreshes (the protocol's
// repeat_dropped_trials), after the page lost focus ([online] repeat_focus_lost), and at
// most `max_repeats` times per original trial, and in all at most `max_fraction` of the
// plan's original trials (rounded down; the browser's [online] max_repeat_fraction): past
// that a bad trial is kept, its drops recorded.
struct RepeatPolicy {
  bool dropped_refreshes = false;
  bool focus_lost = false;
  int max_repeats = 2;
  double max_fraction = 1;
  static RepeatPolicy Of(const protocol::Protocol& p);
};

// What a session shows between trials, and asks at the end.
struct SessionRules {
  RepeatPolicy repeat;
  std::string instructions_start, instructions_block_break, instructions_end;
  std::vector<protocol::QuestionnaireItem> questionnaire;
  std::vector<protocol::Question> questions;  // of every trial, in order (the design's)
  bool ratings = false;  // a rating design: each trial answered on the questions' scales
  int clips_rated = 1;   // clips each question rates in a trial (MUSHRA: its hidden clips)
  static SessionRules Of(const protocol::Protocol& p);
};

inline constexpr const char* kWelcomeBack = "Welcome back. Press any key to continue.";
// A block break's text when the protocol's [instructions] block_break is empty.
inline constexpr const char* kBlockBreakText = "Break. Press any key.";

// Escape while a trial plays pauses it (PauseOf); Escape again stops the session, any
// other key shows the trial again (StepAfterPause). The lab window and the page show these
// words; the window's text screens pause with kScreenPauseText.
inline constexpr const char* kPauseText =
    "Paused. Press Escape again to stop (everything so far is saved), any other key to repeat "
    "this trial.";
inline constexpr const char* kScreenPauseText =
    "Paused. Press Escape again to stop (everything so far is saved), any other key to go on.";
// What the page shows once stopped (the window closes instead; `run --resume` goes on).
inline constexpr const char* kStoppedText =
    "Stopped. Open this link again to continue where you left off.";

// kPause: a trial paused; kStopped: the session stopped at a pause (not finished: it
// resumes at the first unanswered trial, with kWelcomeBack).
enum class StepKind {
  kInstructions,
  kTrial,
  kBlockBreak,
  kEndText,
  kQuestionnaire,
  kDone,
  kPause,
  kStopped
};

// "instructions", "trial", "break", "end", "questionnaire", "done", "pause", "stopped"
// (the page's names).
const char* StepName(StepKind kind);

struct Step {
  StepKind kind = StepKind::kDone;
  std::string text;  // instructions, block break (never empty) and end text
  int trial = 0;     // kTrial, and kBlockBreak (the trial after the break): 1-based
  bool operator==(const Step& o) const {
    return kind == o.kind && text == o.text && trial == o.trial;
  }
};

// The step after block break `block_break` (kind kBlockBreak): the trial it names.
// Session::Continue goes there; the web study sends it with the break, so that the page
// makes up no step of its own.
Step StepAfterBreak(const Step& block_break);

// The pause of trial step `trial` (kind kTrial; Escape pressed while it played, so it was
// not answered): {kPause, kPauseText, trial.trial}. Throws std::logic_error at another
// step. The web study sends it with every trial step, so that the page makes up no step.
Step PauseOf(const Step& trial);
// The step after pause `pause` (kind kPause): `escape_again` stops the session
// ({kStopped, kStoppedText, 0}; every answer so far is stored); another key goes back to
// the paused trial ({kTrial, "", pause.trial}), shown again from its first frame.
Step StepAfterPause(const Step& pause, bool escape_again);

// How a trial was shown, as far as the repeat rules care.
struct TrialQuality {
  int refreshes_dropped = 0;
  int focus_lost = 0;
};

struct TrialAnswer {
  int trial = 0;  // 1-based
  std::string expression;
  bool a_left = false;
  bool response_left = false;  // the answer to the design's first question
  TrialQuality quality;
  // The answers to the design's further questions (questions[1..]), in order: true for
  // the left clip. Exactly one per further question, or the answer is refused.
  std::vector<bool> further_left = {};
  // A rating design's answers: one value per question, in order, each on its scale
  // (protocol::Scale::Takes); response_left and further_left are then unused.
  std::vector<double> ratings = {};
};

enum class Verdict {
  kRecord,      // the next trial, answered: store it (with `repeat` if set)
  kDuplicate,   // an answered trial, the same answer again (a retry): acknowledge
  kConflict,    // an answered trial, a different answer: refuse, keep the first
  kNotPlanned,  // no such trial
  kMismatch,    // the trial is planned with another expression or side, or asks another
                // number of questions than the answer answers
  kNotNext,     // a later trial than the next unanswered one
};

struct AnswerOutcome {
  Verdict verdict = Verdict::kRecord;
  std::string message;  // one line, for the refusals
  // kRecord: the repeat to plan (its index is where it goes; later trials shift by one).
  std::optional<schedule::PlannedTrial> repeat;
  int repeat_of = 0;  // kRecord: the answered trial's repeat_of (0: an original)
};

class Session {
 public:
  // A participant's session as stored: `plan` in presentation order (index 1..n),
  // `answers` the stored responses (trial -> response_left), whether they finished.
  Session(SessionRules rules, std::vector<schedule::PlannedTrial> plan, std::map<int, bool> answers,
          bool finished);

  // The first step: the start instructions, or kWelcomeBack once a trial is answered;
  // kDone for a finished participant. It is also the current step.
  Step Begin();
  // Past a text screen (instructions, block break, end text): the step after it.
  // Throws std::logic_error at a trial or the questionnaire.
  Step Continue();
  // An answer to a trial. kRecord updates the plan (a repeat) and the current step, which
  // is then the step after the answered trial; the other verdicts change nothing.
  AnswerOutcome Answer(const TrialAnswer& a);
  // The questionnaire's answers, checked: every item answered with an answer it takes
  // (formats::QuestionnaireItem::CheckAnswer: one of its options or points, a number in its
  // range, a short text), nothing else. Empty when they are valid, else one line naming
  // the item ("'age' must be a number from 18 to 99 years").
  std::string CheckAnswers(const std::map<std::string, std::string>& answers) const;
  // Whether the session may finish: every planned trial answered. Then kDone is current.
  bool Finish();

  const Step& current() const { return current_; }
  // The step a driver is at once the answered trials are behind it: the next trial, or
  // the break before it, or the end text / questionnaire / done.
  Step StepAfterAnswers() const;
  // The step after the instructions screen (the start text, or kWelcomeBack on resume)
  // once the answered trials are behind it: the next trial with no break before it (the
  // instructions screen stands for the break), or the end text / questionnaire / done.
  // Continue goes there from kInstructions; the web study sends it for an answer a page
  // sends again after a reload, which it answered before showing "welcome back".
  Step StepAfterInstructions() const;
  int next_unanswered() const { return next_; }  // plan size + 1 when all are answered
  const std::vector<schedule::PlannedTrial>& plan() const { return plan_; }
  const schedule::PlannedTrial& trial(int index) const;  // 1-based
  bool finished() const { return finished_; }
  // How often the original of trial `index` has been planned again.
  int RepeatCount(int index) const;
  // Repeats the plan may still take under RepeatPolicy::max_fraction (0 when at the cap).
  int RepeatsLeft() const;

 private:
  Step TrialOrBreak(int index, bool after_answer) const;
  Step EndSteps() const;
  void AdvanceNext();
  SessionRules rules_;
  std::vector<schedule::PlannedTrial> plan_;
  std::map<int, bool> answers_;
  bool finished_ = false;
  int next_ = 1;
  Step current_;
};

// The repeat of planned trial `t` of `plan`: after the last trial of its block, with
// repeat_of naming the original. Pure; Session::Answer uses it.
schedule::PlannedTrial PlanRepeat(const std::vector<schedule::PlannedTrial>& plan,
                                  const schedule::PlannedTrial& t);

// The one pair lookup: the pair of a planned trial (its expression and conditions), or
// for a catch trial (t.catch_kind set) its item's pair of that kind in p.catch_pairs;
// InputError naming the protocol when it has none.
const protocol::Pair& PairOf(const protocol::Protocol& p, const schedule::PlannedTrial& t);

// The movies of a planned trial, as shown: paths relative to the set. `reference` is the
// item's reference clip in an XAB design (shown with both, in lockstep), empty for pairs.
struct ShownMovies {
  std::string left, right, reference = {};
  bool operator==(const ShownMovies& o) const {
    return left == o.left && right == o.right && reference == o.reference;
  }
};
ShownMovies MoviesOf(const protocol::Protocol& p, const schedule::PlannedTrial& t);

}  // namespace facestudy::session
