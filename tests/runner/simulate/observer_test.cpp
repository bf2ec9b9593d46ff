// The simulated observer's questionnaire answers, the --worth items, and the data-only
// simulation's report.
#include "runner/simulate/observer.h"

#include <gtest/gtest.h>

#include "facestudy/common/input_error.h"

namespace facestudy::simulate {
namespace {

Observer AnObserver() {
  Observer o;
  o.male = true, o.age = 27, o.games = 4, o.graphics = 5, o.facial = 2, o.movies = 3;
  return o;
}

protocol::QuestionnaireItem Item(const std::string& id, const std::string& type) {
  protocol::QuestionnaireItem q;
  q.id = id, q.type = type;
  return q;
}

TEST(ObserverAnswers, EachItemTheModelKnowsItsValue) {
  const std::map<std::string, std::string> want = {{"gender", "male"},
                                                   {"age", "27"},
                                                   {"exp_games", "4"},
                                                   {"exp_graphics", "5"},
                                                   {"exp_facial_animation", "2"},
                                                   {"exp_animated_movies", "3"}};
  EXPECT_EQ(ObserverAnswers(AnObserver()), want);
  Observer woman = AnObserver();
  woman.male = false;
  EXPECT_EQ(ObserverAnswers(woman).at("gender"), "female");
}

TEST(SimulatedAnswer, TheValueByItemIdWhateverTheOptionOrder) {
  protocol::QuestionnaireItem gender = Item("gender", "choice");
  gender.options = {"male", "female", "other"};  // the answer, not the place, is the meaning
  EXPECT_EQ(SimulatedAnswer(gender, AnObserver()), "male");
  EXPECT_EQ(SimulatedAnswer(Item("age", "number"), AnObserver()), "27");
  EXPECT_EQ(SimulatedAnswer(Item("exp_graphics", "scale"), AnObserver()), "5");
  EXPECT_EQ(SimulatedAnswer(Item("handedness", "choice"), AnObserver()), "");
}

TEST(SimulatedAnswer, TheDataOnlyStoreGetsTheSameAnswers) {
  const Observer o = DrawObserver(ObserverModel{}, 7, 3);
  for (const auto& [id, value] : ObserverAnswers(o))
    EXPECT_EQ(SimulatedAnswer(Item(id, "choice"), o), value) << id;
}

TEST(ParseWorths, NamesOfTheDesignWithFiniteLogOdds) {
  protocol::Protocol p;
  p.condition_pairs = {{"ours", "baseline"}, {"ours", "lowres"}};
  const std::map<std::string, double> w = ParseWorths({"ours=0.8", "lowres=-0.8", "ours=1.5"}, p);
  EXPECT_EQ(w, (std::map<std::string, double>{{"ours", 1.5}, {"lowres", -0.8}}));
  for (const char* bad : {"ours", "=0.8", "ours=", "ours=0.8x", "ours=inf", "ours=nan"})
    EXPECT_THROW(ParseWorths({bad}, p), InputError) << bad;
  try {
    ParseWorths({"other=1"}, p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "`worth`: 'other' is no condition of the design");
  }
}

TEST(SimulationSummary, BriefReportAsTheCommandPrintsIt) {
  SimulationSummary s;
  s.participants = 19, s.trials = 456, s.mean_preference = 0.57349;
  s.study = "results/study/study.sqlite";
  EXPECT_EQ(s.BriefReport(),
            "SIMULATED participants (not real data): 19 new, 456 trials, mean preference for A "
            "0.573\nstudy: results/study/study.sqlite");
}

}  // namespace
}  // namespace facestudy::simulate
