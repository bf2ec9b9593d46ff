// The session core without a window or HTTP: every step of the shipped protocols' sessions
// in order, a resume after every answered trial, repeats and their limit, the verdicts on
// answers, the questionnaire check, and the store keeping what the core planned.
#include "runner/session/session.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "facestudy/common/input_error.h"
#include "runner/session/stored_session.h"
#include "tests/runner/temp_dir.h"

namespace facestudy::session {
namespace {
namespace fs = std::filesystem;

// A shipped protocol, with pairs named after its expressions (curio2006's come from the
// manifest: twelve stand-ins).
protocol::Protocol Shipped(const std::string& name) {
  protocol::Protocol p =
      protocol::ReadProtocol(fs::path(FACESTUDY_SOURCE_DIR) / "protocols" / name);
  std::vector<std::string> e = p.expressions;
  if (p.pairs_from_manifest)
    for (int k = 1; k <= 12; ++k) e.push_back("Expression" + std::to_string(k));
  for (const auto& x : e) p.pairs.push_back({x, x + "_A.mp4", x + "_B.mp4"});
  return p;
}

TrialAnswer AnswerTo(const schedule::PlannedTrial& t, bool left = true, int dropped = 0,
                     int focus = 0) {
  return {t.index, t.expression, t.a_left, left, {dropped, focus}};
}

// The steps of a whole session answered without drops, from Begin to done.
std::vector<Step> WholeSession(const protocol::Protocol& p) {
  Session s(SessionRules::Of(p), schedule::MakeSchedule(p, "P01"), {}, false);
  std::vector<Step> steps{s.Begin()};
  for (;;) {
    const Step& now = s.current();
    if (now.kind == StepKind::kTrial) {
      EXPECT_EQ(s.Answer(AnswerTo(s.trial(now.trial))).verdict, Verdict::kRecord);
    } else if (now.kind == StepKind::kQuestionnaire) {
      EXPECT_TRUE(s.Finish());
    } else if (now.kind == StepKind::kDone) {
      break;
    } else {
      s.Continue();
    }
    steps.push_back(s.current());
  }
  return steps;
}

class ShippedSessionTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedSessionTest, StepsRunInstructionsTrialsBreaksEndQuestionnaireDone) {
  const protocol::Protocol p = Shipped(GetParam());
  const auto plan = schedule::MakeSchedule(p, "P01");
  const std::vector<Step> steps = WholeSession(p);
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.front(), (Step{StepKind::kInstructions, p.instructions_start, 0}));
  int trials = 0, breaks = 0, expected = 1;
  for (size_t k = 1; k < steps.size(); ++k) {
    const Step& st = steps[k];
    if (st.kind == StepKind::kTrial) {
      EXPECT_EQ(st.trial, expected++);
      ++trials;
    } else if (st.kind == StepKind::kBlockBreak) {
      ++breaks;
      EXPECT_EQ(st.text, p.instructions_block_break);
      EXPECT_EQ(st.trial, expected);  // the break names the trial after it, a new block's first
      EXPECT_NE(plan[static_cast<size_t>(st.trial - 1)].block,
                plan[static_cast<size_t>(st.trial - 2)].block);
    }
  }
  EXPECT_EQ(trials, static_cast<int>(plan.size()));
  EXPECT_EQ(breaks, p.blocks - 1);
  const size_t n = steps.size();
  ASSERT_GE(n, 3u);
  if (p.instructions_end.empty()) {
    EXPECT_EQ(steps[n - 2].kind, StepKind::kQuestionnaire);
  } else {
    EXPECT_EQ(steps[n - 3], (Step{StepKind::kEndText, p.instructions_end, 0}));
    EXPECT_EQ(steps[n - 2].kind, StepKind::kQuestionnaire);
  }
  EXPECT_EQ(steps[n - 1].kind, StepKind::kDone);
}

TEST_P(ShippedSessionTest, AResumeAfterEveryAnsweredTrialWelcomesBackThenGoesOn) {
  const protocol::Protocol p = Shipped(GetParam());
  const auto plan = schedule::MakeSchedule(p, "P01");
  std::map<int, bool> answered;
  for (size_t k = 0; k <= plan.size(); ++k) {
    if (k > 0) answered[static_cast<int>(k)] = k % 2 == 0;
    Session s(SessionRules::Of(p), plan, answered, false);
    EXPECT_EQ(s.next_unanswered(), static_cast<int>(k) + 1);
    EXPECT_EQ(s.Begin().text, k == 0 ? p.instructions_start : std::string(kWelcomeBack));
    const Step after = s.Continue();  // straight on: no break right after "welcome back"
    if (k == plan.size()) {
      EXPECT_EQ(after.kind,
                p.instructions_end.empty() ? StepKind::kQuestionnaire : StepKind::kEndText);
    } else {
      EXPECT_EQ(after, (Step{StepKind::kTrial, "", static_cast<int>(k) + 1}));
      // Where an uninterrupted session would be at this point: the break before a block.
      const bool new_block = k > 0 && plan[k].block != plan[k - 1].block;
      EXPECT_EQ(s.StepAfterAnswers().kind, new_block ? StepKind::kBlockBreak : StepKind::kTrial);
    }
  }
  Session done(SessionRules::Of(p), plan, answered, true);
  EXPECT_EQ(done.Begin().kind, StepKind::kDone);
}

INSTANTIATE_TEST_SUITE_P(Protocols, ShippedSessionTest,
                         ::testing::Values("quick.toml", "curio2006.toml"));

TEST(SessionTest, DroppedRefreshesRepeatATrialAfterItsBlockAtMostTwice) {
  protocol::Protocol p = Shipped("quick.toml");  // 4 pairs x 2 blocks
  p.repeat_dropped_trials = true;
  const auto plan = schedule::MakeSchedule(p, "P01");
  Session s(SessionRules::Of(p), plan, {}, false);
  s.Begin();
  EXPECT_FALSE(s.Answer(AnswerTo(s.trial(1))).repeat);
  const AnswerOutcome first = s.Answer(AnswerTo(s.trial(2), true, 3));
  ASSERT_TRUE(first.repeat);
  EXPECT_EQ(first.repeat->index, 5);  // after block 1's last trial
  EXPECT_EQ(first.repeat->block, 1);
  EXPECT_EQ(first.repeat->repeat_of, 2);
  ASSERT_EQ(s.plan().size(), 9u);
  EXPECT_EQ(s.trial(6).expression, plan[4].expression);  // block 2 moved one place on
  EXPECT_EQ(s.trial(6).index, 6);
  EXPECT_EQ(s.RepeatCount(2), 1);
  s.Answer(AnswerTo(s.trial(3)));
  s.Answer(AnswerTo(s.trial(4)));
  EXPECT_EQ(s.current(), (Step{StepKind::kTrial, "", 5}));  // the repeat, before the break
  const AnswerOutcome second = s.Answer(AnswerTo(s.trial(5), true, 1));
  ASSERT_TRUE(second.repeat);
  EXPECT_EQ(second.repeat_of, 2);
  EXPECT_EQ(second.repeat->index, 6);
  EXPECT_EQ(second.repeat->repeat_of, 2);
  EXPECT_EQ(s.RepeatCount(6), 2);
  EXPECT_FALSE(s.Answer(AnswerTo(s.trial(6), true, 5)).repeat);  // the limit: twice
  EXPECT_EQ(s.current().kind, StepKind::kBlockBreak);
  EXPECT_EQ(s.plan().size(), 10u);
}

// The break is the session core's, text and all: the protocol's, else kBlockBreakText; the
// step after it is the trial it names; after the instructions screen comes no break.
TEST(SessionTest, ABreakCarriesItsTextAndSaysWhatFollowsIt) {
  protocol::Protocol p = Shipped("quick.toml");  // 4 pairs x 2 blocks
  const auto plan = schedule::MakeSchedule(p, "P01");
  std::map<int, bool> block_one;
  for (int k = 1; k <= 4; ++k) block_one[k] = true;
  p.instructions_block_break = "";
  Session s(SessionRules::Of(p), plan, block_one, false);
  const Step brk = s.StepAfterAnswers();
  EXPECT_EQ(brk, (Step{StepKind::kBlockBreak, "Break. Press any key.", 5}));
  EXPECT_EQ(StepAfterBreak(brk), (Step{StepKind::kTrial, "", 5}));
  EXPECT_EQ(s.StepAfterInstructions(), (Step{StepKind::kTrial, "", 5}));  // no break first
  EXPECT_EQ(s.Begin().text, kWelcomeBack);
  EXPECT_EQ(s.Continue(), s.StepAfterInstructions());
  EXPECT_THROW(StepAfterBreak(Step{StepKind::kTrial, "", 5}), std::logic_error);
  p.instructions_block_break = "Rest a while.";
  const Session own(SessionRules::Of(p), plan, block_one, false);
  EXPECT_EQ(own.StepAfterAnswers().text, "Rest a while.");
  std::map<int, bool> all = block_one;
  for (int k = 5; k <= 8; ++k) all[k] = false;
  const Session ended(SessionRules::Of(p), plan, all, false);
  EXPECT_EQ(ended.StepAfterInstructions(), ended.StepAfterAnswers());  // the end steps
  EXPECT_EQ(Session(SessionRules::Of(p), plan, all, true).StepAfterInstructions().kind,
            StepKind::kDone);
}

// Escape at a trial: the pause names its trial and says what the two keys do; Escape again
// stops (the session is not finished: it resumes at the trial with "welcome back"), another
// key shows the same trial again. Both drivers show these words.
TEST(SessionTest, APauseGoesBackToItsTrialOrStopsTheSession) {
  const protocol::Protocol p = Shipped("quick.toml");
  const auto plan = schedule::MakeSchedule(p, "P01");
  Session s(SessionRules::Of(p), plan, {{1, true}, {2, false}}, false);
  s.Begin();
  const Step trial = s.Continue();
  ASSERT_EQ(trial, (Step{StepKind::kTrial, "", 3}));
  const Step pause = PauseOf(trial);
  EXPECT_EQ(pause, (Step{StepKind::kPause, kPauseText, 3}));
  EXPECT_NE(pause.text.find("Escape again to stop"), std::string::npos);
  EXPECT_NE(pause.text.find("repeat this trial"), std::string::npos);
  EXPECT_EQ(StepAfterPause(pause, false), trial);
  const Step stopped = StepAfterPause(pause, true);
  EXPECT_EQ(stopped, (Step{StepKind::kStopped, kStoppedText, 0}));
  EXPECT_EQ(std::string(StepName(pause.kind)), "pause");
  EXPECT_EQ(std::string(StepName(stopped.kind)), "stopped");
  EXPECT_EQ(s.current(), trial);  // a pause changes nothing stored
  EXPECT_EQ(s.next_unanswered(), 3);
  // Stopped there, the same answers resume at trial 3 after "welcome back".
  Session resumed(SessionRules::Of(p), plan, {{1, true}, {2, false}}, false);
  EXPECT_EQ(resumed.Begin().text, kWelcomeBack);
  EXPECT_EQ(resumed.Continue(), trial);
  // Only a trial pauses, and only a pause goes on to the trial or stops.
  EXPECT_THROW(PauseOf(Step{StepKind::kBlockBreak, "Break. Press any key.", 5}), std::logic_error);
  EXPECT_THROW(StepAfterPause(trial, true), std::logic_error);
  EXPECT_NE(std::string(kScreenPauseText).find("Escape again to stop"), std::string::npos);
}

TEST(SessionTest, FocusLossRepeatsOnlyWhenThePolicySaysSo) {
  protocol::Protocol p = Shipped("quick.toml");
  p.repeat_dropped_trials = false;
  const auto plan = schedule::MakeSchedule(p, "P01");
  Session off(SessionRules::Of(p), plan, {}, false);
  EXPECT_FALSE(off.Answer(AnswerTo(plan[0], true, 4, 2)).repeat);
  p.online.repeat_focus_lost = true;
  Session on(SessionRules::Of(p), plan, {}, false);
  EXPECT_FALSE(on.Answer(AnswerTo(plan[0], true, 4, 0)).repeat);
  EXPECT_TRUE(on.Answer(AnswerTo(on.trial(2), true, 0, 1)).repeat);
}

TEST(SessionTest, AnswersAreRecordedOnceInOrderAndRefusedOtherwise) {
  const protocol::Protocol p = Shipped("quick.toml");
  const auto plan = schedule::MakeSchedule(p, "P01");
  Session s(SessionRules::Of(p), plan, {}, false);
  EXPECT_EQ(s.Answer(AnswerTo(plan[1])).verdict, Verdict::kNotNext);
  EXPECT_EQ(s.Answer({99, plan[0].expression, true, true, {}}).verdict, Verdict::kNotPlanned);
  TrialAnswer wrong = AnswerTo(plan[0]);
  wrong.a_left = !wrong.a_left;
  EXPECT_EQ(s.Answer(wrong).verdict, Verdict::kMismatch);
  EXPECT_EQ(s.next_unanswered(), 1);  // a refusal changes nothing
  EXPECT_EQ(s.Answer(AnswerTo(plan[0], true)).verdict, Verdict::kRecord);
  EXPECT_EQ(s.Answer(AnswerTo(plan[0], true)).verdict, Verdict::kDuplicate);
  const AnswerOutcome conflict = s.Answer(AnswerTo(plan[0], false));
  EXPECT_EQ(conflict.verdict, Verdict::kConflict);
  EXPECT_NE(conflict.message.find("first answer stands"), std::string::npos);
  EXPECT_EQ(s.next_unanswered(), 2);
  EXPECT_FALSE(s.Finish());                      // trials remain
  EXPECT_THROW(s.Continue(), std::logic_error);  // at a trial, not a text screen
}

// A design of several questions: an answer carries one answer per further question, or it
// is refused and changes nothing; a repeat after dropped refreshes is the whole trial again
// (the same planned pair and sides), whatever was answered to each question.
TEST(SessionTest, AnAnswerToSeveralQuestionsAnswersEachOfThem) {
  protocol::Protocol p = Shipped("quick.toml");
  p.repeat_dropped_trials = true;
  p.design.questions = {{"natural", "Which face moves more naturally?", 3},
                        {"lipsync", "Which has better lip sync?", 6}};
  const auto plan = schedule::MakeSchedule(p, "P01");
  Session s(SessionRules::Of(p), plan, {}, false);
  const AnswerOutcome none = s.Answer(AnswerTo(plan[0]));
  EXPECT_EQ(none.verdict, Verdict::kMismatch);
  EXPECT_EQ(none.message, "trial 1 asks 2 questions, answered 1");
  TrialAnswer three = AnswerTo(plan[0]);
  three.further_left = {true, false};
  EXPECT_EQ(s.Answer(three).message, "trial 1 asks 2 questions, answered 3");
  EXPECT_EQ(s.next_unanswered(), 1);  // refused: nothing recorded
  TrialAnswer both = AnswerTo(plan[0], true, 2);
  both.further_left = {false};
  const AnswerOutcome out = s.Answer(both);
  EXPECT_EQ(out.verdict, Verdict::kRecord);
  ASSERT_TRUE(out.repeat);
  EXPECT_EQ(out.repeat->expression, plan[0].expression);
  EXPECT_EQ(out.repeat->a_left, plan[0].a_left);
  EXPECT_EQ(out.repeat->repeat_of, 1);
  EXPECT_EQ(s.next_unanswered(), 2);
  // The counterbalancing is the schedule's, as with one question.
  p.design.questions.resize(1);
  const auto one = schedule::MakeSchedule(p, "P01");
  ASSERT_EQ(one.size(), plan.size());
  for (size_t k = 0; k < plan.size(); ++k) {
    EXPECT_EQ(one[k].expression, plan[k].expression) << k;
    EXPECT_EQ(one[k].a_left, plan[k].a_left) << k;
  }
  // One question: no further answers, as before.
  Session single(SessionRules::Of(p), one, {}, false);
  TrialAnswer extra = AnswerTo(one[0]);
  extra.further_left = {true};
  EXPECT_EQ(single.Answer(extra).message, "trial 1 asks 1 question, answered 2");
  EXPECT_EQ(single.Answer(AnswerTo(one[0])).verdict, Verdict::kRecord);
}

TEST(SessionTest, TheQuestionnaireTakesEveryItemWithOneOfItsAnswers) {
  const protocol::Protocol p = Shipped("quick.toml");  // gender (choice), age (number)
  const Session s(SessionRules::Of(p), schedule::MakeSchedule(p, "P01"), {}, false);
  EXPECT_EQ(s.CheckAnswers({{"gender", "female"}, {"age", "31"}}), "");
  EXPECT_NE(s.CheckAnswers({{"gender", "female"}}).find("'age'"), std::string::npos);
  EXPECT_NE(s.CheckAnswers({{"gender", "x"}, {"age", "31"}}).find("options"), std::string::npos);
  EXPECT_NE(s.CheckAnswers({{"gender", "male"}, {"age", "-1"}}).find("number"), std::string::npos);
  EXPECT_NE(s.CheckAnswers({{"gender", "male"}, {"age", "3x"}}).find("number"), std::string::npos);
  EXPECT_NE(s.CheckAnswers({{"gender", "male"}, {"age", "3"}, {"extra", "1"}}), "");
}

TEST(SessionTest, TheQuestionnaireTakesWhatEachItemDeclares) {
  protocol::Protocol p = Shipped("quick.toml");
  protocol::QuestionnaireItem age, familiarity, remarks;
  age.id = "age", age.type = "number", age.minimum = 18, age.maximum = 99, age.unit = "years";
  familiarity.id = "familiarity", familiarity.type = "scale";
  familiarity.minimum = 0, familiarity.maximum = 3;
  remarks.id = "remarks", remarks.type = "text";
  p.questionnaire = {age, familiarity, remarks};
  const Session s(SessionRules::Of(p), schedule::MakeSchedule(p, "P01"), {}, false);
  using Answers = std::map<std::string, std::string>;
  EXPECT_EQ(s.CheckAnswers(Answers{{"age", "18"}, {"familiarity", "0"}, {"remarks", "none"}}), "");
  EXPECT_EQ(s.CheckAnswers(Answers{{"age", "17"}, {"familiarity", "0"}, {"remarks", "none"}}),
            "'age' must be a number from 18 to 99 years");
  EXPECT_EQ(s.CheckAnswers(Answers{{"age", "30"}, {"familiarity", "4"}, {"remarks", "none"}}),
            "'familiarity' is not one of its options: 0, 1, 2, 3");
  EXPECT_EQ(s.CheckAnswers(Answers{{"age", "30"}, {"familiarity", "1"}, {"remarks", "a\nb"}}),
            "'remarks' holds a control character (a tab or a line break)");
  EXPECT_EQ(s.CheckAnswers(Answers{{"age", "30"}, {"familiarity", "1"}}), "no answer to 'remarks'");
}

TEST(SessionTest, ThePairLookupIsOneAndNamesTheProtocol) {
  const protocol::Protocol p = Shipped("quick.toml");
  schedule::PlannedTrial t;
  t.index = 1, t.block = 1, t.expression = "Happy";
  EXPECT_EQ(MoviesOf(p, t).left, "Happy_B.mp4");
  t.a_left = true;
  EXPECT_EQ(MoviesOf(p, t).left, "Happy_A.mp4");
  try {
    t.expression = "Nope";
    PairOf(p, t);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("quick.toml"), std::string::npos);
  }
}

// A catch trial's pair is its item's catch pair of its kind, never the item's pair of the
// design; a kind the protocol has no catch pair of is an error naming the protocol.
TEST(SessionTest, ACatchTrialShowsItsItemsCatchPair) {
  protocol::Protocol p = Shipped("quick.toml");
  p.catch_trials = {1, protocol::kFrozenCondition, 0};
  p.catch_pairs = {{"Happy", "Happy_A.mp4", protocol::FrozenMoviePath("Happy", "A"), "A",
                    protocol::kFrozenCondition}};
  schedule::PlannedTrial t;
  t.index = 2, t.block = 1, t.expression = "Happy", t.a_left = false;
  t.condition_a = "A", t.condition_b = protocol::kFrozenCondition;
  t.catch_kind = protocol::kFrozenCondition;
  EXPECT_EQ(&PairOf(p, t), &p.catch_pairs[0]);
  EXPECT_EQ(MoviesOf(p, t).left, "catch/Happy_A_frozen.mp4");
  EXPECT_EQ(MoviesOf(p, t).right, "Happy_A.mp4");  // the moving clip, the right answer
  t.a_left = true;
  EXPECT_EQ(MoviesOf(p, t).left, "Happy_A.mp4");
  schedule::PlannedTrial regular = t;
  regular.catch_kind.clear(), regular.condition_b = "B";
  EXPECT_EQ(MoviesOf(p, regular).right, "Happy_B.mp4");
  for (const std::string& kind : {std::string(protocol::kIdenticalCondition), std::string()}) {
    schedule::PlannedTrial other = t;
    other.catch_kind = kind;
    if (kind.empty()) other.expression = "Nope";  // a trial of the design the protocol lacks
    try {
      PairOf(p, other);
      ADD_FAILURE() << "no throw for '" << kind << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("quick.toml"), std::string::npos) << e.what();
    }
  }
}

using StoredSessionTest = test::TempDir;

TEST_F(StoredSessionTest, TheStoreKeepsWhatTheCorePlannedAndAReopenedSessionAgrees) {
  protocol::Protocol p = Shipped("quick.toml");
  p.repeat_dropped_trials = true;
  Session core(SessionRules::Of(p), schedule::MakeSchedule(p, "P01"), {}, false);
  {
    store::StudyStore st(dir_);
    st.SavePlan("P01", core.plan());
    const long long id = st.StartSession("P01", {"test", "none", "paced", "0", 60});
    for (int k = 1; k <= 3; ++k) {
      const schedule::PlannedTrial t = core.trial(k);
      const AnswerOutcome out = core.Answer(AnswerTo(t, k != 2, k == 2 ? 1 : 0));
      store::TrialRecord r{"P01", t.expression, t.block, t.index,       t.a_left, k != 2,
                           1,     0.5,          60,      k == 2 ? 1 : 0};
      r.repeat_of = out.repeat_of;
      st.RecordTrial(id, r, out.repeat);
    }
  }
  const store::StudyStore st(dir_);
  const Session again = StoredSession(st, "P01", SessionRules::Of(p));
  ASSERT_EQ(again.plan().size(), core.plan().size());
  for (int k = 1; k <= static_cast<int>(core.plan().size()); ++k) {
    EXPECT_EQ(again.trial(k).expression, core.trial(k).expression) << k;
    EXPECT_EQ(again.trial(k).a_left, core.trial(k).a_left) << k;
    EXPECT_EQ(again.trial(k).repeat_of, core.trial(k).repeat_of) << k;
  }
  EXPECT_EQ(again.next_unanswered(), 4);
  EXPECT_EQ(again.StepAfterAnswers(), core.current());
}

}  // namespace
}  // namespace facestudy::session
