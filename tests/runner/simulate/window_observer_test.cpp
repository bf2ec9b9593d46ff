// The simulated participant of the window: the data-only simulation's draws, trial by
// trial (repeats counted), quick delays in 0.15-0.4 s, and its questionnaire answers.
#include "runner/simulate/window_observer.h"

#include <gtest/gtest.h>

#include "tests/runner/temp_dir.h"

namespace facestudy::simulate {
namespace {

class WindowObserverTest : public test::TempDir {
 protected:
  void SetUp() override {
    TempDir::SetUp();
    p_.pairs = test::WriteItemsManifest(dir_, 4, test::ItemMetrics::kHeadSpeed);
    p_.stimuli = dir_;
  }
  protocol::Protocol p_;
};

TEST_F(WindowObserverTest, WithFullRtEachTrialIsTheDataOnlyDraw) {
  const ObserverModel model;
  WindowObserver w(p_, 5, 2, /*full_rt=*/true, model);
  const Observer o = DrawObserver(model, 5, 2);
  const std::vector<ItemZ> z = StandardisedMetrics(p_);
  ASSERT_EQ(z.size(), 4u);
  EXPECT_NE(z[0].head_speed, z[3].head_speed);           // the metrics reach the draws
  const char* shown[] = {"E0", "E3", "E1", "E3", "E2"};  // E3 again: a repeat
  for (int t = 1; t <= 5; ++t) {
    const std::string e = shown[t - 1];
    const bool a_left = t % 2 == 0;
    const SimulatedResponse want =
        DrawResponse(model, o, z[std::stoul(e.substr(1))], a_left, 5, 2, t);
    const SimulatedResponse got = w.NextTrial(e, a_left);
    EXPECT_EQ(got.left, want.left) << t;
    EXPECT_DOUBLE_EQ(got.rt_s, want.rt_s) << t;
  }
}

// A catch trial in the window is answered as the data-only simulation answers one: right
// (the side of A) at CatchRight, 1 - lapse/2, for its further questions too.
TEST_F(WindowObserverTest, CatchTrialsAreAnsweredRightButForLapses) {
  ObserverModel model;
  model.lapse = 0.3;
  WindowObserver w(p_, 3, 1, /*full_rt=*/true, model);
  const Observer o = DrawObserver(model, 3, 1);
  EXPECT_DOUBLE_EQ(CatchRight(model), 0.85);
  int right = 0, further_right = 0;
  constexpr int kTrials = 2000;
  for (int t = 1; t <= kTrials; ++t) {
    const bool a_left = t % 2 == 0;
    const SimulatedResponse got = w.NextTrial("E1", a_left, /*catch_trial=*/true);
    const SimulatedResponse want = DrawResponseFrom(model, o, CatchRight(model), a_left, 3, 1, t);
    EXPECT_EQ(got.left, want.left) << t;
    right += got.left == a_left;
    further_right += w.NextQuestion("realism", a_left).left == a_left;
  }
  EXPECT_NEAR(static_cast<double>(right) / kTrials, 0.85, 0.03);  // SD about 0.008
  EXPECT_NEAR(static_cast<double>(further_right) / kTrials, 0.85, 0.03);
  // The next trial of the design is the model's again.
  const SimulatedResponse next = w.NextTrial("E1", true);
  EXPECT_EQ(next.left,
            DrawResponse(model, o, StandardisedMetrics(p_)[1], true, 3, 1, kTrials + 1).left);
}

TEST_F(WindowObserverTest, QuickDelaysKeepTheChoices) {
  WindowObserver quick(p_, 9, 1, /*full_rt=*/false);
  WindowObserver full(p_, 9, 1, /*full_rt=*/true);
  bool differ = false;
  for (int t = 1; t <= 40; ++t) {
    const std::string e = "E" + std::to_string(t % 4);
    const SimulatedResponse q = quick.NextTrial(e, t % 3 == 0);
    const SimulatedResponse f = full.NextTrial(e, t % 3 == 0);
    EXPECT_EQ(q.left, f.left) << t;
    EXPECT_GE(q.rt_s, 0.15) << t;
    EXPECT_LE(q.rt_s, 0.4) << t;
    differ |= q.rt_s != f.rt_s;
  }
  EXPECT_TRUE(differ);
}

TEST_F(WindowObserverTest, AnExpressionNotOfTheProtocolGetsZeroMetrics) {
  const ObserverModel model;
  WindowObserver w(p_, 3, 4, true, model);
  const SimulatedResponse want =
      DrawResponse(model, DrawObserver(model, 3, 4), ItemZ{}, true, 3, 4, 1);
  const SimulatedResponse got = w.NextTrial("Unknown", true);
  EXPECT_EQ(got.left, want.left);
  EXPECT_DOUBLE_EQ(got.rt_s, want.rt_s);
}

TEST_F(WindowObserverTest, AnswersAsTheObserverModel) {
  const WindowObserver w(p_, 3, 4, false);
  protocol::QuestionnaireItem age;
  age.id = "age", age.type = "number";
  EXPECT_EQ(w.Answer(age), std::to_string(DrawObserver(ObserverModel{}, 3, 4).age));
}

}  // namespace
}  // namespace facestudy::simulate
