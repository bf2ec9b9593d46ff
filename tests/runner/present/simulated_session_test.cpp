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
