// Ranking the conditions of a study from its trials: the paper's A/B study gains a
// ranking that is the logit of its pooled preference and changes no value of the
// per-expression analysis; a three-condition study is ranked in the order its observer
// model puts the worths, and its per-expression analysis is of the first pair alone.
#include "analysis/study/condition_ranking.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/study/study_analysis.h"

namespace facestudy::study {
namespace {

// Trials of `participants` people over `items` items: each pair of `conditions` in both
// orders per item, chosen by a Bradley-Terry observer with `worth` (log-odds).
std::vector<Trial> Simulated(const std::vector<std::string>& conditions,
                             const std::vector<double>& worth, int participants, int items,
                             int repeats, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Trial> out;
  for (int p = 0; p < participants; ++p) {
    int trial = 0;
    for (int r = 0; r < repeats; ++r)
      for (int e = 0; e < items; ++e)
        for (size_t i = 0; i < conditions.size(); ++i)
          for (size_t j = i + 1; j < conditions.size(); ++j) {
            Trial t;
            t.participant = "P" + std::to_string(p + 10);
            t.expression = "E" + std::to_string(e);
            t.block = r + 1, t.trial = ++trial;
            t.condition_a = conditions[i], t.condition_b = conditions[j];
            t.a_left = (trial % 2) == 0;
            const double pa = 1 / (1 + std::exp(-(worth[i] - worth[j])));
            t.chose_a = u(rng) < pa;
            t.response_left = t.chose_a == t.a_left;
            t.rt_s = 1;
            out.push_back(t);
          }
  }
  return out;
}

TEST(ConditionRankingTest, TwoConditionsGiveTheLogitOfThePooledPreference) {
  const auto trials = Simulated({"A", "B"}, {0.4, 0}, 12, 6, 4, 3);
  const auto r = RankConditions(trials);
  ASSERT_TRUE(r.has_value());
  double wins = 0;
  for (const auto& t : trials) wins += t.chose_a;
  const double p = wins / static_cast<double>(trials.size());
  ASSERT_EQ(r->conditions, (std::vector<std::string>{"A", "B"}));
  EXPECT_NEAR(r->bradley_terry.log_worth[1], -std::log(p / (1 - p)), 1e-8);
  ASSERT_EQ(r->overall.size(), 1u);
  EXPECT_EQ(r->overall[0].n, static_cast<int>(trials.size()));
  EXPECT_EQ(r->per_item.size(), 6u);
  // The per-expression analysis is the same with or without the ranking beside it.
  StudyTables tables;
  tables.trials = trials;
  const StudyResults with = AnalyzeStudy(tables);
  EXPECT_TRUE(with.ranking.has_value());
  EXPECT_EQ(with.condition_a, "A");
  EXPECT_NEAR(with.overall_mean, p, 1e-12);
  for (const auto& n : with.notes) EXPECT_EQ(n.find("pairs of conditions"), std::string::npos);
}

TEST(ConditionRankingTest, ThreeConditionsAreRankedAndTheFirstPairAnalysed) {
  const auto trials = Simulated({"ours", "base", "low"}, {0, -0.7, -1.5}, 30, 8, 2, 7);
  const auto r = RankConditions(trials);
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->bradley_terry.status, stats::BradleyTerryStatus::kConverged);
  const auto& w = r->bradley_terry.log_worth;
  EXPECT_GT(w[0], w[1]);
  EXPECT_GT(w[1], w[2]);
  for (int k = 1; k < 3; ++k)
    EXPECT_NEAR(w[k], k == 1 ? -0.7 : -1.5, 4 * r->bradley_terry.se[k]) << k;
  EXPECT_GT(r->thurstone.estimate.scale[0], r->thurstone.estimate.scale[2]);
  EXPECT_EQ(r->overall.size(), 3u);
  EXPECT_EQ(r->per_item.size(), 8u * 3u);
  StudyTables tables;
  tables.trials = trials;
  const StudyResults a = AnalyzeStudy(tables);
  EXPECT_EQ(a.condition_a, "ours");
  EXPECT_EQ(a.condition_b, "base");
  bool noted = false;
  for (const auto& n : a.notes) noted |= n.find("3 pairs of conditions") != std::string::npos;
  EXPECT_TRUE(noted);
  // The per-expression analysis is of the ours-base trials only: with as many trials in
  // every cell, its overall mean is their pooled proportion preferring ours.
  double ours = 0, n = 0;
  for (const auto& t : trials)
    if (t.condition_b == "base") ours += t.chose_a, ++n;
  EXPECT_NEAR(a.overall_mean, ours / n, 1e-12);
}

// A covariate of the item that follows the preference correlates with it; one of the item
// and condition enters as its difference within the pair.
TEST(ConditionRankingTest, CovariatesAreCorrelatedWithEachPairsPreference) {
  std::vector<Trial> trials;
  for (int e = 0; e < 5; ++e)
    for (int k = 0; k < 10; ++k) {
      Trial t;
      t.participant = "P" + std::to_string(k), t.expression = "E" + std::to_string(e);
      t.condition_a = "ours", t.condition_b = "base";
      t.chose_a = k < 3 + e;  // 30 %, 40 %, ..., 70 % preferring ours
      trials.push_back(t);
    }
  Covariates cov;
  for (int e = 0; e < 5; ++e) {
    cov.item["speed"]["E" + std::to_string(e)] = 10.0 * e;
    cov.condition["ms"]["E" + std::to_string(e)] = {{"ours", 5.0 - e}, {"base", 5.0}};
  }
  cov.item["flat"] = {{"E0", 1}, {"E1", 1}, {"E2", 1}, {"E3", 1}, {"E4", 1}};
  const auto rows = CorrelateCovariates(trials, cov);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& r : rows) {
    EXPECT_EQ(r.n, 5) << r.covariate;
    if (r.covariate == "flat") {
      EXPECT_FALSE(r.r.has_value());
      continue;
    }
    ASSERT_TRUE(r.r.has_value()) << r.covariate;
    EXPECT_NEAR(*r.r, r.covariate == "speed" ? 1.0 : -1.0, 1e-12) << r.covariate;
    EXPECT_EQ(r.difference, r.covariate == "ms");
  }
}

TEST(ConditionRankingTest, NoTrialsIsNoRanking) {
  EXPECT_FALSE(RankConditions({}).has_value());
}

}  // namespace
}  // namespace facestudy::study
