// The observer model at the window's keys: typed screens to keys, the questionnaire by
// the answer's meaning, and the run's line.
#include "runner/present/simulated_session.h"

#include <gtest/gtest.h>

#include "tests/runner/temp_dir.h"

namespace facestudy::present {
namespace {

class SimulatedSessionTest : public test::TempDir {
 protected:
  void SetUp() override {
    TempDir::SetUp();
    p_.pairs = test::WriteItemsManifest(dir_, 2, test::ItemMetrics::kNone);
    p_.stimuli = dir_;
    p_.key_left = "F", p_.key_right = "J";
    protocol::QuestionnaireItem gender, age, games;
    gender.id = "gender", gender.options = {"other", "male", "female"};  // not the usual order
    age.id = "age", age.type = "number";
    games.id = "exp_games", games.type = "scale";
    p_.questionnaire = {gender, age, games};
  }
  protocol::Protocol p_;
};

TEST_F(SimulatedSessionTest, TrialsPressTheProtocolsKeysAsTheObserverDraws) {
  auto observer = std::make_shared<simulate::WindowObserver>(p_, 4, 2, true);
  simulate::WindowObserver twin(p_, 4, 2, true);
  const Autopilot pilot = ObserverAutopilot(p_, observer);
  int left = 0;
  for (int t = 1; t <= 30; ++t) {
    const simulate::SimulatedResponse want = twin.NextTrial("E1", t % 2 == 0);
    const AutopilotKey got = pilot(ScreenKind::kTrial, t % 2 == 0, "E1");
    EXPECT_EQ(got.key, want.left ? "F" : "J") << t;
    EXPECT_DOUBLE_EQ(got.delay_s, want.rt_s) << t;
    left += want.left;
  }
  EXPECT_GT(left, 0);
  EXPECT_LT(left, 30);
}

// A trial's further questions: the protocol's keys by the observer's rule on the trial's
// item, the same for the same participant and seed, a draw of its own for each question.
TEST_F(SimulatedSessionTest, FurtherQuestionsAreDrawnPerTrialAndQuestion) {
  const Autopilot pilot =
      ObserverAutopilot(p_, std::make_shared<simulate::WindowObserver>(p_, 4, 2, false));
  const Autopilot twin =
      ObserverAutopilot(p_, std::make_shared<simulate::WindowObserver>(p_, 4, 2, false));
  int first_a = 0, lipsync_a = 0, same_as_first = 0, same_as_other = 0;
  constexpr int kTrials = 400;
  for (int t = 1; t <= kTrials; ++t) {
    const bool a_left = t % 2 == 0;
    const AutopilotKey first = pilot(ScreenKind::kTrial, a_left, "E1");
    const AutopilotKey lipsync = pilot(ScreenKind::kFurtherQuestion, a_left, "lipsync");
    const AutopilotKey realism = pilot(ScreenKind::kFurtherQuestion, a_left, "realism");
    EXPECT_EQ(twin(ScreenKind::kTrial, a_left, "E1").key, first.key) << t;
    const AutopilotKey again = twin(ScreenKind::kFurtherQuestion, a_left, "lipsync");
    EXPECT_EQ(again.key, lipsync.key) << t;
    EXPECT_DOUBLE_EQ(again.delay_s, lipsync.delay_s) << t;
    EXPECT_EQ(twin(ScreenKind::kFurtherQuestion, a_left, "realism").key, realism.key) << t;
    ASSERT_TRUE(lipsync.key == "F" || lipsync.key == "J") << lipsync.key;
    EXPECT_GE(lipsync.delay_s, 0.15);
    EXPECT_LE(lipsync.delay_s, 0.4);
    first_a += (first.key == "F") == a_left;
    lipsync_a += (lipsync.key == "F") == a_left;
    same_as_first += lipsync.key == first.key;
    same_as_other += lipsync.key == realism.key;
  }
  // Draws of their own: not the first question's answer again, nor each other's (one draw
  // reused would agree on every trial).
  EXPECT_LT(same_as_first, kTrials);
  EXPECT_LT(same_as_other, kTrials);
  // The same rule on the same item: the pair's first condition chosen about as often.
  EXPECT_NEAR(lipsync_a / double(kTrials), first_a / double(kTrials), 0.15);
}

TEST_F(SimulatedSessionTest, QuestionsByTheAnswersMeaningAndTextScreensBySpace) {
  const simulate::Observer o = simulate::DrawObserver(simulate::ObserverModel{}, 4, 2);
  const Autopilot pilot =
      ObserverAutopilot(p_, std::make_shared<simulate::WindowObserver>(p_, 4, 2, false));
  const AutopilotKey gender = pilot(ScreenKind::kQuestion, false, "gender");
  EXPECT_EQ(gender.key, o.male ? "2" : "3");
  EXPECT_DOUBLE_EQ(gender.delay_s, 0.05);
  EXPECT_EQ(pilot(ScreenKind::kQuestion, false, "age").key, std::to_string(o.age));
  EXPECT_EQ(pilot(ScreenKind::kQuestion, false, "exp_games").key, std::to_string(o.games));
  EXPECT_EQ(pilot(ScreenKind::kQuestion, false, "handedness").key, "1");  // not the model's
  const AutopilotKey text = pilot(ScreenKind::kInstructions, false, "");
  EXPECT_EQ(text.key, "SPACE");
  EXPECT_DOUBLE_EQ(text.delay_s, 0.05);
}

// A lab's own items, which the model knows nothing of, are answered from their
// declarations: a text typed, a number of its range typed, a scale's point by its key.
TEST_F(SimulatedSessionTest, ALabsOwnItemsGetTheKeysOfTheirDeclaredAnswers) {
  protocol::QuestionnaireItem remarks, years, familiarity;
  remarks.id = "remarks", remarks.type = "text";
  years.id = "years", years.type = "number", years.minimum = 3, years.maximum = 7;
  familiarity.id = "familiarity", familiarity.type = "scale";
  familiarity.minimum = 0, familiarity.maximum = 2;
  p_.questionnaire = {remarks, years, familiarity};
  for (int index = 1; index <= 10; ++index) {
    const Autopilot pilot =
        ObserverAutopilot(p_, std::make_shared<simulate::WindowObserver>(p_, 4, index, false));
    EXPECT_EQ(pilot(ScreenKind::kQuestion, false, "remarks").key, "simulated");
    const std::string typed = pilot(ScreenKind::kQuestion, false, "years").key;
    EXPECT_EQ(years.CheckAnswer(typed), "") << typed;
    const std::string key = pilot(ScreenKind::kQuestion, false, "familiarity").key;
    ASSERT_EQ(key.size(), 1u) << key;
    EXPECT_TRUE(key[0] >= '1' && key[0] <= '3') << key;  // points 0, 1, 2
  }
}

TEST_F(SimulatedSessionTest, OptionsResumeAndNameTheParticipant) {
  const SessionOptions o = SimulatedSessionOptions(p_, "S03", 1, 3);
  EXPECT_EQ(o.participant, "S03");
  EXPECT_TRUE(o.resume);
  EXPECT_FALSE(o.allow_finished);
  ASSERT_TRUE(o.autopilot);
  EXPECT_EQ(o.autopilot(ScreenKind::kInstructions, false, "").key, "SPACE");
}

TEST(WindowSimulationSummary, BriefReport) {
  WindowSimulationSummary s;
  s.trials = 48;
  EXPECT_EQ(s.BriefReport(),
            "SIMULATED participants (not real data) in the real window: 48 trials");
}

}  // namespace
}  // namespace facestudy::present
