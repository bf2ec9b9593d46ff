// The observer fitted to a pilot: a large pilot drawn from a known observer (worths, the
// participants' spread, the side bias) gives that observer back; its power model carries
// the worth differences, spread and lapse; a pilot that cannot inform the fit is refused.
#include "runner/simulate/pilot_observer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "facestudy/common/input_error.h"

namespace facestudy::simulate {
namespace {

protocol::Protocol Design() {
  protocol::Protocol p;
  p.file = "design.toml";
  p.blocks = 4;
  p.condition_pairs = {{"ours", "base"}, {"ours", "low"}, {"base", "low"}};
  for (const char* item : {"E1", "E2", "E3"})
    for (const auto& [a, b] : p.condition_pairs) p.pairs.push_back({item, "", "", a, b});
  return p;
}

// Every participant answers every item and pair 4 times, the sides alternating, through
// the simulator's own observer and draws.
std::vector<formats::Trial> Pilot(const ObserverModel& m, int participants, uint64_t seed) {
  std::vector<formats::Trial> out;
  const protocol::Protocol p = Design();
  for (int i = 1; i <= participants; ++i) {
    const Observer o = DrawObserver(m, seed, i);
    int trial = 0;
    for (int b = 1; b <= 4; ++b)
      for (const protocol::Pair& pair : p.pairs) {
        formats::Trial t;
        t.participant = "P" + std::to_string(i), t.expression = pair.expression;
        t.block = b, t.trial = ++trial, t.a_left = (trial % 2) == 0;
        t.condition_a = pair.condition_a, t.condition_b = pair.condition_b;
        const double pa = PreferFirst(m, o, t.condition_a, t.condition_b, {});
        const SimulatedResponse r = DrawResponseFrom(m, o, pa, t.a_left, seed, i, trial);
        t.response_left = r.left, t.chose_a = r.left == t.a_left;
        out.push_back(t);
      }
  }
  return out;
}

TEST(PilotObserverTest, ALargePilotGivesItsObserverBack) {
  ObserverModel truth;
  truth.worth = {{"ours", 0.0}, {"base", -0.6}, {"low", -1.4}};
  truth.bias_sd = 0.5, truth.side_sd = 0.4, truth.lapse = 0;
  const PilotObserverFit fit = FitPilotObserver(Pilot(truth, 300, 3), Design(), "pilot.csv");
  EXPECT_EQ(fit.participants, 300);
  EXPECT_EQ(fit.trials, 300 * 36);
  ASSERT_EQ(fit.conditions, (std::vector<std::string>{"ours", "base", "low"}));
  EXPECT_EQ(fit.model.worth.at("ours"), 0.0);
  EXPECT_NEAR(fit.model.worth.at("base"), -0.6, 0.1);
  EXPECT_NEAR(fit.model.worth.at("low"), -1.4, 0.12);
  EXPECT_NEAR(fit.model.bias_sd, 0.5, 0.12);
  EXPECT_NEAR(fit.model.side_sd, 0.4, 0.12);
  EXPECT_EQ(fit.model.lapse, 0.0);  // inside the worths

  ObserverModel flat = truth;
  flat.bias_sd = 0, flat.side_sd = 0;
  const PilotObserverFit none = FitPilotObserver(Pilot(flat, 300, 4), Design(), "pilot.csv");
  EXPECT_LT(none.model.bias_sd, 0.15);
  EXPECT_LT(none.model.side_sd, 0.15);
}

TEST(PilotObserverTest, APilotOfThePapersDesignSetsTheIntercept) {
  // A against B is answered by the paper's model, so the pilot's preference goes into the
  // intercept, with no slopes it cannot know.
  protocol::Protocol p;
  p.file = "paper.toml";
  p.condition_pairs = {{"A", "B"}};
  std::vector<formats::Trial> pilot;
  for (int i = 1; i <= 40; ++i)
    for (int t = 1; t <= 24; ++t) {
      formats::Trial x;
      x.participant = "P" + std::to_string(i), x.expression = "E" + std::to_string(t % 3);
      x.trial = t, x.a_left = t % 2 == 0, x.response_left = x.a_left == (t % 4 != 0);
      x.chose_a = t % 4 != 0;  // A in 3 of 4: log-odds ln 3
      pilot.push_back(x);
    }
  const PilotObserverFit fit = FitPilotObserver(pilot, p, "pilot.csv");
  EXPECT_NEAR(fit.model.intercept, std::log(3.0), 0.05);
  EXPECT_EQ(fit.model.speed_slope, 0.0);
  EXPECT_EQ(fit.model.duration_slope, 0.0);
  EXPECT_EQ(fit.model.movies_slope, 0.0);
}

TEST(PilotObserverTest, ThePowerModelCarriesTheObserver) {
  ObserverModel m;
  m.worth = {{"base", -0.5}, {"low", -1.5}};  // ours not named: 0
  m.bias_sd = 0.3, m.lapse = 0.1;
  const PilotModel pm = ObserverPowerModel(m, Design());
  ASSERT_EQ(pm.items, (std::vector<std::string>{"E1", "E2", "E3"}));
  ASSERT_EQ(pm.logit.cols(), 3);
  for (Eigen::Index e = 0; e < 3; ++e) {
    EXPECT_DOUBLE_EQ(pm.logit(e, 0), 0.5);
    EXPECT_DOUBLE_EQ(pm.logit(e, 1), 1.5);
    EXPECT_DOUBLE_EQ(pm.logit(e, 2), 1.0);
  }
  EXPECT_EQ(pm.participant_sd, 0.3);
  EXPECT_EQ(pm.lapse, 0.1);
}

TEST(PilotObserverTest, APilotThatCannotInformTheFitIsRefused) {
  ObserverModel m;
  m.worth = {{"base", -0.5}};
  EXPECT_THROW(FitPilotObserver(Pilot(m, 1, 5), Design(), "pilot.csv"), InputError);
  std::vector<formats::Trial> some = Pilot(m, 5, 6);
  std::erase_if(some, [](const formats::Trial& t) { return t.condition_b == "low"; });
  try {
    FitPilotObserver(some, Design(), "pilot.csv");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pilot.csv: has no trial of ours against low"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace facestudy::simulate
