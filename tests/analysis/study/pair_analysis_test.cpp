// The analysis of every condition pair: a three-condition study with known win
// probabilities (every pair found and oriented as declared, wins counted whichever way
// round a trial names the pair, the exact intervals holding the simulated proportions at
// their nominal rate, Holm in the order of the p values), a hand-made case against R's
// binom.test and t.test, and what AnalyzeStudy adds without changing the rest.
#include "analysis/study/pair_analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/study/study_analysis.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/random.h"
#include "tests/analysis/study_fixtures.h"

namespace facestudy::study {
namespace {
using study_fixtures::kTrue;
using study_fixtures::ThreeConditions;
using study_fixtures::TruePair;
using study_fixtures::TrueProportion;

PairAnalysisOptions Declared() {
  PairAnalysisOptions o;
  o.conditions = {"ours", "baseline", "lowres"};
  return o;
}

TEST(PairAnalysis, EveryPairOrientedAsDeclaredWithWinsCountedEitherWayRound) {
  const StudyTables t = ThreeConditions(30, 4, 7);
  const PairAnalysis a = AnalyzePairs(t, Declared());
  ASSERT_EQ(a.pairs.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const PairResult& r = a.pairs[static_cast<size_t>(k)];
    EXPECT_EQ(r.first, kTrue[k].first);
    EXPECT_EQ(r.second, kTrue[k].second);
    EXPECT_EQ(r.participants.size(), 30u);
    ASSERT_EQ(r.items.size(), 4u);
    // Wins of the first condition, counted here from the trials themselves.
    std::map<std::string, std::pair<int, int>> per_participant;  // wins, trials
    int wins = 0, wins_e2 = 0;
    for (const Trial& tr : t.trials) {
      const bool ab = tr.condition_a == r.first && tr.condition_b == r.second;
      const bool ba = tr.condition_b == r.first && tr.condition_a == r.second;
      if (!ab && !ba) continue;
      const int won = ab ? tr.chose_a : 1 - tr.chose_a;
      wins += won;
      if (tr.expression == "E2") wins_e2 += won;
      per_participant[tr.participant].first += won, ++per_participant[tr.participant].second;
    }
    EXPECT_EQ(r.overall.trials, 30 * 4 * 4);
    EXPECT_EQ(r.overall.wins, wins);
    EXPECT_DOUBLE_EQ(r.overall.proportion, wins / 480.0);
    EXPECT_EQ(r.items[2].item, "E2");
    EXPECT_EQ(r.items[2].trials, 120);
    EXPECT_EQ(r.items[2].wins, wins_e2);
    double mean = 0;
    for (const auto& [name, w] : per_participant) mean += static_cast<double>(w.first) / w.second;
    EXPECT_EQ(r.overall.test.n, 30);
    EXPECT_NEAR(r.overall.test.mean, mean / 30, 1e-12);
    EXPECT_EQ(r.overall.test.df, 29);
    EXPECT_GT(r.overall.test.t, 0) << "every pair's first condition is preferred";
    EXPECT_LT(r.overall.test.d_ci_low, r.overall.test.cohen_d);
    EXPECT_GT(r.overall.test.d_ci_high, r.overall.test.cohen_d);
    if (k < 2) {  // 0.7 and 0.85 over 16 trials each: t about 9 and 20
      EXPECT_GT(r.overall.test.t, 5);
      EXPECT_GT(r.overall.test.cohen_d, 1);
      EXPECT_GT(r.overall.bayes.bf10, 1000);
      EXPECT_NEAR(r.overall.bayes.bf_plus0 / r.overall.bayes.bf10, 2, 1e-3);
    }
  }
  // Declared the other way round, each proportion is of the other condition.
  PairAnalysisOptions reversed;
  reversed.conditions = {"lowres", "baseline", "ours"};
  const PairAnalysis b = AnalyzePairs(t, reversed);
  ASSERT_EQ(b.pairs.size(), 3u);
  EXPECT_EQ(b.pairs[0].first, "lowres");
  EXPECT_EQ(b.pairs[0].second, "baseline");
  EXPECT_EQ(b.pairs[0].overall.wins, 480 - a.pairs[2].overall.wins);
  EXPECT_NEAR(b.pairs[0].overall.test.t, -a.pairs[2].overall.test.t, 1e-9);
  EXPECT_EQ(b.pairs[2].first, "baseline");
  EXPECT_EQ(b.pairs[2].second, "ours");
}

// Over 20 seeds, the 95 % intervals of the 3 pairs x (4 items + overall) hold the
// simulated proportions at about their nominal rate (Clopper-Pearson is conservative),
// and they are narrow enough to say something.
TEST(PairAnalysis, ExactIntervalsHoldTheSimulatedProportions) {
  int cells = 0, held = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const PairAnalysis a = AnalyzePairs(ThreeConditions(30, 4, seed), Declared());
    ASSERT_EQ(a.pairs.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      const PairResult& r = a.pairs[static_cast<size_t>(k)];
      const PairCell& o = r.overall;
      ++cells, held += (o.interval.low <= kTrue[k].p_first && kTrue[k].p_first <= o.interval.high);
      EXPECT_LT(o.interval.high - o.interval.low, 0.12);
      EXPECT_LT(o.interval.low, o.proportion);
      EXPECT_GT(o.interval.high, o.proportion);
      for (int e = 0; e < 4; ++e) {
        const stats::ProportionInterval& ci = r.items[static_cast<size_t>(e)].interval;
        const double truth = TrueProportion(kTrue[k], e);
        ++cells, held += (ci.low <= truth && truth <= ci.high);
      }
    }
  }
  EXPECT_EQ(cells, 300);
  EXPECT_GE(held, 270) << "at most 10 % of the 95 % intervals miss";
  EXPECT_LT(held, 300) << "an interval that never misses is too wide";
}

// Holm over the pairs: the smallest p times 3, the next times 2 (at least the first's),
// the largest as it is (at least the second's); per item the same among that item's cells.
TEST(PairAnalysis, HolmAdjustsOverThePairsInTheOrderOfTheirP) {
  PairAnalysisOptions o = Declared();
  o.tail = stats::Tail::kGreater;
  const PairAnalysis a = AnalyzePairs(ThreeConditions(12, 2, 3), o);
  ASSERT_EQ(a.pairs.size(), 3u);
  std::vector<const PairCell*> cells;
  for (const PairResult& r : a.pairs) cells.push_back(&r.overall);
  std::sort(cells.begin(), cells.end(),
            [](const PairCell* x, const PairCell* y) { return x->test.p < y->test.p; });
  const double h0 = std::min(1.0, 3 * cells[0]->test.p);
  const double h1 = std::max(h0, std::min(1.0, 2 * cells[1]->test.p));
  const double h2 = std::max(h1, cells[2]->test.p);
  EXPECT_DOUBLE_EQ(cells[0]->p_adjusted, h0);
  EXPECT_DOUBLE_EQ(cells[1]->p_adjusted, h1);
  EXPECT_DOUBLE_EQ(cells[2]->p_adjusted, h2);
  EXPECT_GT(cells[0]->p_adjusted, cells[0]->test.p);
  for (int e = 0; e < 4; ++e) {
    std::vector<double> p;
    for (const PairResult& r : a.pairs) p.push_back(r.items[static_cast<size_t>(e)].test.p);
    const std::vector<double> holm = stats::Holm(p);
    for (size_t k = 0; k < 3; ++k)
      EXPECT_EQ(a.pairs[k].items[static_cast<size_t>(e)].p_adjusted, holm[k]);
  }
}

Trial Made(const std::string& who, const std::string& a, const std::string& b, int chose_a) {
  Trial t;
  t.participant = who, t.expression = "E0", t.condition_a = a, t.condition_b = b;
  t.chose_a = chose_a;
  return t;
}

// Three participants win 3, 2 and 4 of 4 for "x": 9 of 12. R: binom.test(9, 12) gives
// [0.42814153812181088, 0.94513935547200723]; t.test(c(.75, .5, 1), mu = .5) t =
// sqrt(3), df 2, p 0.22540333075851657 two-sided, 0.11270166537925828 greater; d = 1.
TEST(PairAnalysis, AHandMadePairEqualsRsBinomTestAndTTest) {
  StudyTables t;
  const int wins[3] = {3, 2, 4};
  for (int p = 0; p < 3; ++p)
    for (int i = 0; i < 4; ++i) {
      const bool flip = i % 2 == 1;  // "y" named first in half the trials
      const int x_won = i < wins[p];
      t.trials.push_back(Made("P" + std::to_string(p), flip ? "y" : "x", flip ? "x" : "y",
                              flip ? 1 - x_won : x_won));
    }
  t.trials.push_back(Made("P0", "x", "x", 1));  // a condition against itself: left out
  const PairAnalysis two = AnalyzePairs(t);     // no order given: x, as first named
  ASSERT_EQ(two.pairs.size(), 1u);
  const PairCell& c = two.pairs[0].overall;
  EXPECT_EQ(two.pairs[0].first, "x");
  EXPECT_EQ(c.trials, 12);
  EXPECT_EQ(c.wins, 9);
  EXPECT_NEAR(c.interval.low, 0.42814153812181088, 1e-9);
  EXPECT_NEAR(c.interval.high, 0.94513935547200723, 1e-9);
  EXPECT_NEAR(c.test.t, 1.7320508075688774, 1e-9);
  EXPECT_NEAR(c.test.p, 0.22540333075851657, 1e-9);
  EXPECT_NEAR(c.test.cohen_d, 1.0, 1e-12);
  EXPECT_EQ(c.p_adjusted, c.test.p) << "one pair: Holm changes nothing";
  ASSERT_EQ(two.pairs[0].items.size(), 1u);
  EXPECT_EQ(two.pairs[0].items[0].wins, 9);
  ASSERT_EQ(two.notes.size(), 1u);
  EXPECT_NE(two.notes[0].find("against itself"), std::string::npos);
  PairAnalysisOptions greater;
  greater.tail = stats::Tail::kGreater;
  EXPECT_NEAR(AnalyzePairs(t, greater).pairs[0].overall.test.p, 0.11270166537925828, 1e-9);
  // The pairs in the order the trials first name them, when no order is declared.
  t.trials.insert(t.trials.begin(), Made("P0", "z", "x", 1));
  const PairAnalysis seen = AnalyzePairs(t);
  ASSERT_EQ(seen.pairs.size(), 2u);
  EXPECT_EQ(seen.pairs[0].first, "z");
  EXPECT_EQ(seen.pairs[0].second, "x");
  EXPECT_TRUE(std::isnan(seen.pairs[0].overall.test.p)) << "one participant: no t test";
  EXPECT_EQ(seen.pairs[1].overall.p_adjusted, seen.pairs[1].overall.test.p)
      << "an undefined test is not counted by Holm";
  PairAnalysisOptions bad;
  bad.confidence = 1;
  EXPECT_THROW(AnalyzePairs(t, bad), InputError);
}

// AnalyzeStudy adds every pair, in the design's order, beside the per-expression analysis
// of its first pair.
TEST(PairAnalysis, AnalyzeStudyAddsEveryPairInTheDesignsOrder) {
  StudyTables t = ThreeConditions(10, 2, 5);
  t.conditions = {"ours", "baseline", "lowres"};
  const StudyResults r = AnalyzeStudy(t);
  ASSERT_EQ(r.pairs.pairs.size(), 3u);
  EXPECT_EQ(r.pairs.pairs[0].first, r.condition_a);
  EXPECT_EQ(r.pairs.pairs[0].second, r.condition_b);
  EXPECT_EQ(r.pairs.pairs[1].first, "ours");
  EXPECT_EQ(r.pairs.pairs[1].second, "lowres");
  EXPECT_EQ(r.pairs.tail, stats::Tail::kTwo);
  EXPECT_EQ(r.pairs.items, r.expressions);
}

}  // namespace
}  // namespace facestudy::study
