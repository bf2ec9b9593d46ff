// Each pair's Bayes factors and two-tailed t test against R: the participants' shares of
// every pair of a three-condition study (per pair over items, and per item) go to R's
// BayesFactor::ttestBF and t.test, and facestudy's pair analysis gives the same BF10 and
// BF+0 within 1e-4 relative and the same t and p. Live where R and BayesFactor are
// installed (the README's set-up installs them; CI requires them).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/study/pair_analysis.h"
#include "tests/analysis/stats/r_reference.h"
#include "tests/analysis/study_fixtures.h"

namespace facestudy::study {
namespace {

// Each participant's share of the pair's trials (of `item`, or of every item when empty)
// in which `first` was chosen, in the order the trials name the participants.
std::vector<double> Shares(const StudyTables& t, const std::string& first,
                           const std::string& second, const std::string& item) {
  std::vector<std::string> order;
  std::map<std::string, std::pair<int, int>> won;
  for (const Trial& x : t.trials) {
    const bool pair = (x.condition_a == first && x.condition_b == second) ||
                      (x.condition_a == second && x.condition_b == first);
    if (!pair || (!item.empty() && x.expression != item)) continue;
    if (!won.count(x.participant)) order.push_back(x.participant);
    const bool first_won = (x.condition_a == first) == static_cast<bool>(x.chose_a);
    won[x.participant].first += first_won, ++won[x.participant].second;
  }
  std::vector<double> out;
  for (const auto& p : order) out.push_back(double(won[p].first) / won[p].second);
  return out;
}

TEST(PairBayesFactors, EqualRsTtestBFAndTTestForEveryPairAndItem) {
  FACESTUDY_REQUIRE_R_PACKAGE("BayesFactor", "r-cran-bayesfactor");
  const StudyTables t = study_fixtures::ThreeConditions(15, 2, 21);
  PairAnalysisOptions o;
  o.conditions = {"ours", "baseline", "lowres"};
  const PairAnalysis a = AnalyzePairs(t, o);
  std::ostringstream lines;
  lines.precision(17);
  std::vector<const PairCell*> cells;
  for (const PairResult& r : a.pairs) {
    for (const PairCell* c : {&r.overall, &r.items[0], &r.items[3]}) {
      const std::vector<double> x = Shares(t, r.first, r.second, c->item);
      ASSERT_EQ(static_cast<int>(x.size()), c->test.n);
      for (double v : x) lines << v << " ";
      lines << "\n";
      cells.push_back(c);
    }
  }
  std::istringstream r(test::RunRScript("pair_bayes_reference.R", lines.str()));
  double bf10 = 0, bfp = 0, tr = 0, p = 0;
  size_t k = 0;
  while (r >> bf10 >> bfp >> tr >> p) {
    ASSERT_LT(k, cells.size());
    const PairCell& c = *cells[k++];
    EXPECT_NEAR(c.bayes.bf10 / bf10, 1, 1e-4) << k;
    EXPECT_NEAR(c.bayes.bf_plus0 / bfp, 1, 1e-4) << k;
    EXPECT_NEAR(c.test.t, tr, 1e-5 * std::max(1.0, std::abs(tr))) << k;
    EXPECT_NEAR(c.test.p, p, 1e-6) << k;
  }
  EXPECT_EQ(k, cells.size());
}

}  // namespace
}  // namespace facestudy::study
