#include "runner/session/session.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "facestudy/common/input_error.h"

namespace facestudy::session {

RepeatPolicy RepeatPolicy::Of(const protocol::Protocol& p) {
  RepeatPolicy r;
  // A MUSHRA trial's clips wait for a late frame rather than drop it, and its participant
  // pauses and scrubs at will: late refreshes are stored, never a reason to ask it again.
  r.dropped_refreshes = p.repeat_dropped_trials && !p.design.mushra();
  r.focus_lost = p.online.repeat_focus_lost;
  return r;
}

SessionRules SessionRules::Of(const protocol::Protocol& p) {
  const std::string block_break =
      p.instructions_block_break.empty() ? kBlockBreakText : p.instructions_block_break;
  SessionRules r{RepeatPolicy::Of(p), p.instructions_start, block_break,       p.instructions_end,
                 p.questionnaire,     p.design.questions,   p.design.ratings()};
  if (p.design.mushra() && !p.pairs.empty())
    r.clips_rated = static_cast<int>(p.pairs.front().hidden.size());
  return r;
}

const char* StepName(StepKind kind) {
  switch (kind) {
    case StepKind::kInstructions:
      return "instructions";
    case StepKind::kTrial:
      return "trial";
    case StepKind::kBlockBreak:
      return "break";
    case StepKind::kEndText:
      return "end";
    case StepKind::kQuestionnaire:
      return "questionnaire";
    case StepKind::kDone:
      return "done";
    case StepKind::kPause:
      return "pause";
    case StepKind::kStopped:
      return "stopped";
  }
  return "done";
}

Session::Session(SessionRules rules, std::vector<schedule::PlannedTrial> plan,
                 std::map<int, bool> answers, bool finished)
    : rules_(std::move(rules)),
      plan_(std::move(plan)),
      answers_(std::move(answers)),
      finished_(finished) {
  for (size_t k = 0; k < plan_.size(); ++k)
    if (plan_[k].index != static_cast<int>(k) + 1)
      throw std::logic_error("session: the plan is not numbered 1..n in order");
  AdvanceNext();
  current_ = Begin();
}

void Session::AdvanceNext() {
  next_ = 1;
  while (next_ <= static_cast<int>(plan_.size()) && answers_.count(next_)) ++next_;
}

const schedule::PlannedTrial& Session::trial(int index) const {
  if (index < 1 || index > static_cast<int>(plan_.size()))
    throw std::logic_error("session: trial " + std::to_string(index) + " is not planned");
  return plan_[static_cast<size_t>(index - 1)];
}

Step Session::EndSteps() const {
  if (finished_) return {StepKind::kDone, "", 0};
  if (!rules_.instructions_end.empty()) return {StepKind::kEndText, rules_.instructions_end, 0};
  return {StepKind::kQuestionnaire, "", 0};
}

Step Session::TrialOrBreak(int index, bool after_answer) const {
  if (index > static_cast<int>(plan_.size())) return EndSteps();
  if (after_answer && index > 1 && trial(index).block != trial(index - 1).block)
    return {StepKind::kBlockBreak, rules_.instructions_block_break, index};
  return {StepKind::kTrial, "", index};
}

Step Session::StepAfterAnswers() const {
  if (finished_) return {StepKind::kDone, "", 0};
  return TrialOrBreak(next_, true);
}

Step Session::StepAfterInstructions() const {
  if (finished_) return {StepKind::kDone, "", 0};
  return TrialOrBreak(next_, false);
}

Step StepAfterBreak(const Step& block_break) {
  if (block_break.kind != StepKind::kBlockBreak)
    throw std::logic_error(std::string("session: no block break to continue past at step ") +
                           StepName(block_break.kind));
  return {StepKind::kTrial, "", block_break.trial};
}

Step PauseOf(const Step& trial) {
  if (trial.kind != StepKind::kTrial)
    throw std::logic_error(std::string("session: no trial to pause at step ") +
                           StepName(trial.kind));
  return {StepKind::kPause, kPauseText, trial.trial};
}

Step StepAfterPause(const Step& pause, bool escape_again) {
  if (pause.kind != StepKind::kPause)
    throw std::logic_error(std::string("session: no pause to go on from at step ") +
                           StepName(pause.kind));
  if (escape_again) return {StepKind::kStopped, kStoppedText, 0};
  return {StepKind::kTrial, "", pause.trial};
}

Step Session::Begin() {
  if (finished_)
    current_ = {StepKind::kDone, "", 0};
  else
    current_ = {StepKind::kInstructions, next_ == 1 ? rules_.instructions_start : kWelcomeBack, 0};
  return current_;
}

Step Session::Continue() {
  switch (current_.kind) {
    case StepKind::kInstructions:
      current_ = StepAfterInstructions();
      break;
    case StepKind::kBlockBreak:
      current_ = StepAfterBreak(current_);
      break;
    case StepKind::kEndText:
      current_ = {StepKind::kQuestionnaire, "", 0};
      break;
    default:
      throw std::logic_error(std::string("session: no text screen to continue past at step ") +
                             StepName(current_.kind));
  }
  return current_;
}

int Session::RepeatCount(int index) const {
  const schedule::PlannedTrial& t = trial(index);
  const int original = t.repeat_of > 0 ? t.repeat_of : t.index;
  return static_cast<int>(std::count_if(plan_.begin(), plan_.end(),
                                        [&](const auto& q) { return q.repeat_of == original; }));
}

int Session::RepeatsLeft() const {
  const auto repeats =
      std::count_if(plan_.begin(), plan_.end(), [](const auto& q) { return q.repeat_of > 0; });
  const auto originals = static_cast<long>(plan_.size()) - repeats;
  const auto cap = static_cast<long>(std::floor(rules_.repeat.max_fraction * originals + 1e-9));
  return static_cast<int>(std::max<long>(0, cap - repeats));
}

schedule::PlannedTrial PlanRepeat(const std::vector<schedule::PlannedTrial>& plan,
                                  const schedule::PlannedTrial& t) {
  int end = 0;
  for (const auto& q : plan)
    if (q.block == t.block) end = std::max(end, q.index);
  schedule::PlannedTrial r = t;
  r.index = end + 1;
  r.repeat_of = t.repeat_of > 0 ? t.repeat_of : t.index;
  return r;
}

AnswerOutcome Session::Answer(const TrialAnswer& a) {
  AnswerOutcome out;
  const std::string name = "trial " + std::to_string(a.trial);
  if (a.trial < 1 || a.trial > static_cast<int>(plan_.size()))
    return {Verdict::kNotPlanned, name + " is not planned", std::nullopt, 0};
  const schedule::PlannedTrial planned = trial(a.trial);  // a copy: the plan may change
  if (planned.expression != a.expression || planned.a_left != a.a_left)
    return {Verdict::kMismatch,
            name + " is planned as " + planned.expression +
                (planned.a_left ? " (A left)" : " (A right)"),
            std::nullopt, 0};
  // Every question of the trial answered: the first in response_left, the others in order.
  // A MUSHRA trial: each question of every clip, question by question.
  const size_t clips = rules_.ratings ? static_cast<size_t>(std::max(rules_.clips_rated, 1)) : 1;
  const size_t asked = std::max<size_t>(rules_.questions.size(), 1) * clips;
  const size_t answered = rules_.ratings ? a.ratings.size() : a.further_left.size() + 1;
  if (answered != asked)
    return {Verdict::kMismatch,
            name + " asks " + std::to_string(asked) + (asked == 1 ? " question" : " questions") +
                ", answered " + std::to_string(answered),
            std::nullopt, 0};
  for (size_t i = 0; rules_.ratings && i < asked; ++i)
    if (!rules_.questions[i / clips].scale.Takes(a.ratings[i]))
      return {Verdict::kMismatch,
              name + ": " + std::to_string(a.ratings[i]) + " is not on the scale of question '" +
                  rules_.questions[i / clips].id + "'",
              std::nullopt, 0};
  const auto stored = answers_.find(a.trial);
  if (stored != answers_.end()) {
    if (stored->second == a.response_left) return {Verdict::kDuplicate, "", std::nullopt, 0};
    return {Verdict::kConflict, name + " was already answered differently: the first answer stands",
            std::nullopt, 0};
  }
  if (a.trial != next_)
    return {Verdict::kNotNext, name + " is not the next one (" + std::to_string(next_) + ")",
            std::nullopt, 0};
  out.repeat_of = planned.repeat_of;
  const RepeatPolicy& r = rules_.repeat;
  const bool bad = (r.dropped_refreshes && a.quality.refreshes_dropped > 0) ||
                   (r.focus_lost && a.quality.focus_lost > 0);
  if (bad && RepeatCount(a.trial) < r.max_repeats && RepeatsLeft() > 0) {
    out.repeat = PlanRepeat(plan_, planned);
    for (auto& q : plan_)
      if (q.index >= out.repeat->index) ++q.index;
    plan_.insert(plan_.begin() + (out.repeat->index - 1), *out.repeat);
  }
  answers_[a.trial] = a.response_left;
  AdvanceNext();
  current_ = StepAfterAnswers();
  return out;
}

std::string Session::CheckAnswers(const std::map<std::string, std::string>& answers) const {
  for (const auto& item : rules_.questionnaire) {
    const auto it = answers.find(item.id);
    if (it == answers.end()) return "no answer to '" + item.id + "'";
    if (const std::string problem = item.CheckAnswer(it->second); !problem.empty())
      return "'" + item.id + "' " + problem;
  }
  if (answers.size() != rules_.questionnaire.size()) return "an item the protocol does not ask";
  return "";
}

bool Session::Finish() {
  if (next_ <= static_cast<int>(plan_.size())) return false;
  finished_ = true;
  current_ = {StepKind::kDone, "", 0};
  return true;
}

const protocol::Pair& PairOf(const protocol::Protocol& p, const schedule::PlannedTrial& t) {
  if (!t.catch_kind.empty()) {  // a catch trial: its item's catch pair of that kind
    const bool identical = t.catch_kind == protocol::kIdenticalCondition;
    for (const auto& pair : p.catch_pairs)
      if (pair.expression == t.expression &&
          (identical ? pair.condition_a == protocol::kIdenticalCondition
                     : pair.condition_b == t.catch_kind))
        return pair;
    throw InputError(p.file.string(), 0,
                     "has no catch trial of kind " + t.catch_kind + " for expression " +
                         t.expression + " (a [catch] table of that kind is needed)");
  }
  for (const auto& pair : p.pairs)
    if (pair.expression == t.expression && pair.condition_a == t.condition_a &&
        pair.condition_b == t.condition_b)
      return pair;
  throw InputError(p.file.string(), 0,
                   "has no pair for expression " + t.expression + " (" + t.condition_a +
                       " against " + t.condition_b + ")");
}

ShownMovies MoviesOf(const protocol::Protocol& p, const schedule::PlannedTrial& t) {
  const protocol::Pair& pair = PairOf(p, t);
  return t.a_left ? ShownMovies{pair.movie_a, pair.movie_b, pair.reference}
                  : ShownMovies{pair.movie_b, pair.movie_a, pair.reference};
}

}  // namespace facestudy::session
