// Paired comparisons against R 4.2.2 Patched with BradleyTerry2 1.1.2 (Debian 12's
// r-cran-bradleyterry2): known answers from tests/tools/paired_comparison_reference.R, a
// live comparison on random designs when R and BradleyTerry2 are installed (skipped with a
// message otherwise), and the properties that hold whatever the reference: two conditions
// give the logit of the pooled proportion, worths do not depend on the labels, simulated
// worths come back within their SEs, the bootstrap repeats for a seed, Holm is monotone.
#include "analysis/stats/paired_comparison.h"

#include <gtest/gtest.h>

#include <boost/math/distributions/normal.hpp>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/stats/tests.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/random.h"
#include "tests/analysis/stats/r_reference.h"

namespace facestudy::stats {
namespace {

std::vector<std::string> Names(int k) {
  std::vector<std::string> n;
  for (int i = 0; i < k; ++i) n.push_back("C" + std::to_string(i));
  return n;
}

// A pooled table from "i j wins_i wins_j" rows, as the R script reads them.
struct PairRow {
  int i, j, wi, wj;
};

WinCounts FromPairs(int k, const std::vector<PairRow>& rows) {
  Eigen::MatrixXi w = Eigen::MatrixXi::Zero(k, k);
  for (const PairRow& r : rows) w(r.i, r.j) += r.wi, w(r.j, r.i) += r.wj;
  return CountWins(Names(k), {w});
}

double LogChooseSum(const std::vector<PairRow>& rows) {
  double s = 0;
  for (const PairRow& r : rows)
    s += std::lgamma(r.wi + r.wj + 1.0) - std::lgamma(r.wi + 1.0) - std::lgamma(r.wj + 1.0);
  return s;
}

// Stigler's journal citations (BradleyTerry2's `citations`: Biometrika, Comm Statist,
// JASA, JRSS-B; "i wins" = i cited by j), and an incomplete 5-condition design.
const std::vector<PairRow> kCitations = {{0, 1, 730, 33}, {0, 2, 498, 320}, {0, 3, 221, 284},
                                         {1, 2, 68, 813}, {1, 3, 17, 276},  {2, 3, 142, 325}};
const std::vector<PairRow> kIncomplete = {{0, 1, 12, 8}, {0, 2, 15, 5},  {0, 3, 9, 11},
                                          {1, 2, 7, 13}, {1, 4, 10, 10}, {2, 3, 4, 16},
                                          {3, 4, 14, 6}};
struct Known {
  const std::vector<PairRow>* rows;
  int k, reference;
  std::vector<double> lambda, se, thurstone;
  double r_loglik, deviance;
};

// Rscript tests/tools/paired_comparison_reference.R [thurstone] < designs, each "design K
// REF" and its rows; R 4.2.2 Patched, BradleyTerry2 1.1.2.
const Known kFromR[] = {
    {&kCitations,
     4,
     0,
     {0, -2.9490724968439093, -0.47956976975199267, 0.26895405581947152},
     {0, 0.1025453355112088, 0.060588729248230701, 0.070829965111141271},
     {0, -1.6358453516919489, -0.29950560473734866, 0.10199682056210543},
     -20.196940327226464,
     4.2933839698889855},
    {&kIncomplete,
     5,
     2,
     {0.74921955937092288, -0.082843772230726295, 0, 1.0547734825288551, 0.047379385251475149},
     {0.33690636148131708, 0.34168342023828485, 0, 0.3589386068847783, 0.44429311965117435},
     {0.483241505959559, -0.031283938078964735, 0, 0.67883294948083406, 0.061574249346914342},
     -13.302627818837493,
     3.3115341820459001},
};

TEST(PairedComparisonBradleyTerry, EqualsBTmKnownAnswersWithin1e6) {
  for (const Known& k : kFromR) {
    const WinCounts c = FromPairs(k.k, *k.rows);
    const BradleyTerryFit fit = BradleyTerry(c, {.reference = k.reference});
    ASSERT_EQ(fit.status, BradleyTerryStatus::kConverged) << fit.BriefReport();
    for (int i = 0; i < k.k; ++i) {
      EXPECT_NEAR(fit.log_worth[i], k.lambda[i], 1e-6) << i;
      EXPECT_NEAR(fit.se[i], k.se[i], 1e-6) << i;
      EXPECT_NEAR(fit.ci_high[i] - fit.log_worth[i], 1.959963984540054 * k.se[i], 1e-6) << i;
    }
    EXPECT_NEAR(fit.log_likelihood + LogChooseSum(*k.rows), k.r_loglik, 1e-6);
    EXPECT_NEAR(fit.deviance, k.deviance, 1e-6);
    EXPECT_EQ(fit.residual_df, static_cast<int>(k.rows->size()) - (k.k - 1));
    const ThurstoneScale t = ThurstoneCaseV(c, k.reference);
    for (int i = 0; i < k.k; ++i) EXPECT_NEAR(t.scale[i], k.thurstone[i], 1e-9) << i;
    // The likelihood equations: each condition's wins equal its expected wins.
    for (int i = 0; i < k.k; ++i) {
      double expected = 0;
      for (int j = 0; j < k.k; ++j)
        expected += (c.pooled(i, j) + c.pooled(j, i)) /
                    (1 + std::exp(fit.log_worth[j] - fit.log_worth[i])) * (i != j);
      EXPECT_NEAR(expected, c.pooled.row(i).sum(), 1e-9) << i;
    }
  }
}

TEST(PairedComparisonBradleyTerry, TwoConditionsGiveTheLogitOfThePooledProportion) {
  for (const auto& [w1, w0] : {std::pair{30, 10}, std::pair{3, 17}, std::pair{1, 1}}) {
    const BradleyTerryFit fit = BradleyTerry(FromPairs(2, {{1, 0, w1, w0}}));
    ASSERT_EQ(fit.status, BradleyTerryStatus::kConverged);
    const double p = w1 / double(w1 + w0);
    EXPECT_NEAR(fit.log_worth[1], std::log(p / (1 - p)), 1e-12);
    EXPECT_NEAR(fit.se[1], std::sqrt(1.0 / w1 + 1.0 / w0), 1e-12);  // 1 / (n p (1 - p))
    EXPECT_EQ(fit.log_worth[0], 0);
    EXPECT_EQ(fit.se[0], 0);
    EXPECT_NEAR(fit.deviance, 0, 1e-9);  // one pair: the model is saturated
  }
}

TEST(PairedComparisonBradleyTerry, IsInvariantToRelabelling) {
  const WinCounts c = FromPairs(4, kCitations);
  const BradleyTerryFit fit = BradleyTerry(c, {.reference = 1});
  const std::vector<int> perm = {2, 0, 3, 1};  // new index of old condition i is perm[i]
  Eigen::MatrixXi w(4, 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) w(perm[i], perm[j]) = c.pooled(i, j);
  const BradleyTerryFit moved = BradleyTerry(CountWins(Names(4), {w}), {.reference = perm[1]});
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(moved.log_worth[perm[i]], fit.log_worth[i], 1e-10) << i;
    EXPECT_NEAR(moved.se[perm[i]], fit.se[i], 1e-10) << i;
  }
  EXPECT_NEAR(moved.log_likelihood, fit.log_likelihood, 1e-9);
  // Another reference shifts every lambda by one constant.
  const BradleyTerryFit other = BradleyTerry(c, {.reference = 3});
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(other.log_worth[i] - other.log_worth[1], fit.log_worth[i], 1e-10) << i;
}

// 200 participants x 6 pairs x 20 comparisons, simulated from known log-worths.
std::vector<Comparison> Simulate(const std::vector<double>& lambda, int participants, int per_pair,
                                 uint64_t seed) {
  Random rng(seed);
  std::vector<Comparison> out;
  const int k = static_cast<int>(lambda.size());
  for (int p = 0; p < participants; ++p)
    for (int i = 0; i < k; ++i)
      for (int j = i + 1; j < k; ++j)
        for (int r = 0; r < per_pair; ++r) {
          const bool i_wins = rng.Uniform() < 1 / (1 + std::exp(lambda[j] - lambda[i]));
          out.push_back({p, i_wins ? i : j, i_wins ? j : i});
        }
  return out;
}

TEST(PairedComparisonBradleyTerry, RecoversSimulatedWorthsWithinTheirSe) {
  const std::vector<double> truth = {0, 0.8, -0.5, 1.5};
  for (uint64_t seed : {1, 2, 3}) {
    const WinCounts c = CountWins(Names(4), 50, Simulate(truth, 50, 4, seed));
    const BradleyTerryFit fit = BradleyTerry(c);
    ASSERT_EQ(fit.status, BradleyTerryStatus::kConverged);
    for (int i = 1; i < 4; ++i) {
      EXPECT_LT(std::abs(fit.log_worth[i] - truth[i]), 3 * fit.se[i]) << seed << " " << i;
      EXPECT_GT(fit.se[i], 0.05);
      EXPECT_LT(fit.se[i], 0.2);
    }
    // Thurstone's scale is a probit counterpart: same order, about lambda / 1.7.
    const ThurstoneScale t = ThurstoneCaseV(c);
    for (int i = 1; i < 4; ++i) EXPECT_NEAR(t.scale[i] * 1.7, truth[i], 0.25) << seed << " " << i;
  }
}

TEST(PairedComparisonBradleyTerry, ReportsAnMleThatDoesNotExistWithoutIterating) {
  // C2 never loses, so C0 and C1 never win against it; then {C0, C1} never beat {C2, C3}.
  BradleyTerryFit fit = BradleyTerry(FromPairs(3, {{0, 1, 5, 4}, {0, 2, 0, 6}, {1, 2, 0, 3}}));
  EXPECT_EQ(fit.status, BradleyTerryStatus::kNoFiniteMle);
  EXPECT_EQ(fit.iterations, 0);
  EXPECT_TRUE(std::isnan(fit.log_worth[1]));
  EXPECT_NE(fit.message.find("'C0', 'C1' never win against 'C2'"), std::string::npos)
      << fit.message;
  fit = BradleyTerry(FromPairs(4, {{0, 1, 2, 2}, {2, 3, 1, 1}, {0, 2, 0, 3}, {1, 3, 0, 2}}));
  EXPECT_EQ(fit.status, BradleyTerryStatus::kNoFiniteMle);
  EXPECT_NE(fit.message.find("'C0', 'C1' never win against 'C2', 'C3'"), std::string::npos)
      << fit.message;
  fit = BradleyTerry(FromPairs(2, {{0, 1, 0, 9}}));
  EXPECT_NE(fit.BriefReport().find("condition 'C0' never wins against 'C1'"), std::string::npos);
  // A nearly separated design still converges (large, finite worths).
  fit = BradleyTerry(FromPairs(3, {{0, 1, 1, 400}, {1, 2, 1, 400}, {0, 2, 1, 400}}));
  EXPECT_EQ(fit.status, BradleyTerryStatus::kConverged) << fit.BriefReport();
  EXPECT_GT(fit.log_worth[2], 10);
}

TEST(PairedComparisonPreferences, BinomialTestsAndHolmOverThePairsTested) {
  // C0 v C1: 8 of 10 -> p = 2 * 56 / 1024; C0 v C2 never compared; C1 v C2: 15 of 20.
  const std::vector<PairPreference> pp =
      PairPreferences(FromPairs(3, {{0, 1, 8, 2}, {1, 2, 15, 5}}));
  ASSERT_EQ(pp.size(), 2u);
  EXPECT_EQ(std::vector({pp[0].i, pp[0].j, pp[0].n, pp[0].wins_i}), std::vector({0, 1, 10, 8}));
  EXPECT_DOUBLE_EQ(pp[0].proportion, 0.8);
  EXPECT_NEAR(pp[0].p, 0.109375, 1e-12);
  EXPECT_NEAR(pp[1].p, 0.041389465332031250, 1e-12);  // R: binom.test(15, 20)$p.value
  EXPECT_NEAR(pp[1].p_holm, 2 * pp[1].p, 1e-12);
  EXPECT_NEAR(pp[0].p_holm, pp[0].p, 1e-12);  // max(2 * 0.0414, 0.109)
  // The same p as the general test (stats/tests.h) sums from the densities.
  for (int n : {1, 2, 7, 10, 31, 200})
    for (int w = 0; w <= n; w += 1 + n / 9) {
      const double p = PairPreferences(FromPairs(2, {{0, 1, w, n - w}}))[0].p;
      EXPECT_NEAR(p, BinomialTestTwoSided(w, n, 0.5), 1e-12 + 1e-9 * p) << w << " of " << n;
    }
  // Holm: adjusted >= raw, and monotone in the raw order.
  const std::vector<PairPreference> many = PairPreferences(FromPairs(4, kCitations));
  std::vector<size_t> order(many.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return many[a].p < many[b].p; });
  for (size_t r = 0; r < order.size(); ++r) {
    EXPECT_GE(many[order[r]].p_holm, many[order[r]].p);
    EXPECT_LE(many[order[r]].p_holm, 1.0);
    if (r) {
      EXPECT_GE(many[order[r]].p_holm, many[order[r - 1]].p_holm);
    }
  }
}

TEST(PairedComparisonThurstone, RecoversExactScalesAndIsTheRowMeanWhenComplete) {
  // Proportions that are exactly Phi(s_i - s_j) give the scale back.
  const std::vector<double> s = {0, 0.4, -0.3, 1.1};
  const boost::math::normal phi;
  const int n = 1000000;
  std::vector<PairRow> rows;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const int wi = static_cast<int>(std::lround(n * boost::math::cdf(phi, s[i] - s[j])));
      if (i != 0 || j != 3) rows.push_back({i, j, wi, n - wi});  // incomplete: no C0 v C3
    }
  const ThurstoneScale t = ThurstoneCaseV(FromPairs(4, rows));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(t.scale[i], s[i], 1e-5) << i;
  EXPECT_TRUE(std::isnan(t.z(0, 3)));
  // A complete design: the row means of z, the reference's subtracted.
  const WinCounts c = FromPairs(4, kCitations);
  const ThurstoneScale full = ThurstoneCaseV(c, 1);
  const Eigen::VectorXd means =
      full.z.array().isNaN().select(0.0, full.z.array()).rowwise().mean().matrix();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(full.scale[i], means[i] - means[1], 1e-12) << i;
  // The clipping rule: a unanimous pair is Phi^-1(1 - 1 / (2 n)).
  const ThurstoneScale clipped = ThurstoneCaseV(FromPairs(2, {{0, 1, 10, 0}}));
  EXPECT_NEAR(clipped.z(0, 1), boost::math::quantile(phi, 0.95), 1e-12);
  EXPECT_NEAR(clipped.scale[1], -clipped.z(0, 1), 1e-12);
}

TEST(PairedComparisonThurstone, BootstrapIsDeterministicForASeed) {
  const WinCounts c = CountWins(Names(4), 40, Simulate({0, 0.5, -0.4, 1}, 40, 3, 9));
  ThurstoneBootstrapOptions o;
  o.draws = 300, o.seed = 42, o.reference = 2;
  const ThurstoneBootstrap a = BootstrapThurstoneCaseV(c, o), b = BootstrapThurstoneCaseV(c, o);
  EXPECT_EQ(a.ci_low, b.ci_low);
  EXPECT_EQ(a.ci_high, b.ci_high);
  EXPECT_EQ(a.seed, 42u);
  EXPECT_EQ(a.draws_used + a.draws_skipped, 300);
  EXPECT_EQ(a.draws_used, 300);
  o.seed = 43;
  const ThurstoneBootstrap d = BootstrapThurstoneCaseV(c, o);
  EXPECT_NE(a.ci_low, d.ci_low);
  for (int i = 0; i < 4; ++i) {
    EXPECT_LE(a.ci_low[i], a.estimate.scale[i]) << i;
    EXPECT_GE(a.ci_high[i], a.estimate.scale[i]) << i;
    // The percentile interval spans about 2 x 1.96 bootstrap SEs.
    if (i != 2) {
      EXPECT_NEAR((a.ci_high[i] - a.ci_low[i]) / (2 * 1.96 * a.se[i]), 1, 0.2) << i;
    }
  }
  EXPECT_EQ(a.ci_low[2], 0);
  EXPECT_EQ(a.ci_high[2], 0);
  // Two participants who each compared a different pair: many resamples lose a pair.
  const WinCounts sparse = CountWins(Names(3), 2, {{0, 0, 1}, {0, 1, 0}, {1, 1, 2}, {1, 2, 1}});
  const ThurstoneBootstrap s = BootstrapThurstoneCaseV(sparse, {.draws = 200});
  EXPECT_GT(s.draws_skipped, 50);
  EXPECT_EQ(s.draws_used + s.draws_skipped, 200);
}

TEST(PairedComparisonInput, BadInputThrowsInputErrorNamingThePlace) {
  auto message = [](auto f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([] { CountWins({"A"}, 1, {}); }),
            "comparisons: need at least 2 conditions, found 1");
  EXPECT_EQ(message([] {
              CountWins(Names(2), 1, {{0, 0, 1}, {0, 2, 1}});
            }),
            "comparisons: comparison 2: condition 2 is not in 0..1");
  EXPECT_EQ(message([] {
              CountWins(Names(2), 1, {{1, 0, 1}});
            }),
            "comparisons: comparison 1: participant 1 is not in 0..0");
  EXPECT_EQ(message([] {
              CountWins(Names(2), 1, {{0, 1, 1}});
            }),
            "comparisons: comparison 1: condition 'C1' is compared with itself");
  EXPECT_EQ(message([] {
              CountWins(Names(3), 1, {{0, 0, 1}});
            }),
            "comparisons: condition 'C2' is in no comparison");
  EXPECT_EQ(message([] {
              CountWins(Names(4), 1, {{0, 0, 1}, {0, 3, 2}});
            }),
            "comparisons: the conditions 'C0', 'C1' are never compared with 'C2', 'C3'");
  EXPECT_EQ(message([] { CountWins(Names(2), {Eigen::MatrixXi::Zero(3, 3)}); }),
            "comparisons: participant 0: win matrix is 3 by 3, not 2 by 2");
  const WinCounts c = FromPairs(2, {{0, 1, 3, 4}});
  EXPECT_EQ(message([&] { BradleyTerry(c, {.reference = 2}); }),
            "comparisons: reference condition 2 is not in 0..1");
  EXPECT_EQ(message([&] { BootstrapThurstoneCaseV(c, {.draws = 0}); }),
            "comparisons: bootstrap draws must be at least 1");
  // The two ways in give the same counts.
  const std::vector<Comparison> x = {{0, 0, 1}, {1, 1, 0}, {1, 0, 1}};
  const WinCounts a = CountWins(Names(2), 2, x);
  const WinCounts b = CountWins(Names(2), a.by_participant);
  EXPECT_EQ(a.pooled, b.pooled);
  EXPECT_EQ(a.pooled(0, 1), 2);
}

// Every number the R script prints for `designs` ("design K REF" blocks), `mode` its argument.
std::vector<double> FromR(const std::string& designs, const std::string& mode) {
  std::istringstream r(test::RunRScript("paired_comparison_reference.R", designs, mode));
  std::vector<double> out;
  for (double x = 0; r >> x;) out.push_back(x);
  return out;
}

// Random connected designs with a finite MLE, through R itself, when it is here.
TEST(PairedComparisonBradleyTerry, EqualsBTmOnRandomDesignsWhenRIsInstalled) {
  FACESTUDY_REQUIRE_R_PACKAGE("BradleyTerry2", "r-cran-bradleyterry2");
  Random rng(5);
  std::vector<std::vector<PairRow>> designs;
  std::ostringstream in;
  for (int d = 0; d < 8; ++d) {
    const int k = 3 + d % 4;
    designs.emplace_back();
    in << "design " << k << " " << d % k << "\n";
    for (int i = 0; i < k; ++i)
      for (int j = i + 1; j < k; ++j) {
        if (j != i + 1 && rng.Uniform() < 0.25) continue;  // the chain keeps it connected
        const int n = rng.Int(6, 40), wi = rng.Int(1, n - 1);
        designs.back().push_back({i, j, wi, n - wi});
        in << i << " " << j << " " << wi << " " << n - wi << "\n";
      }
  }
  const std::vector<double> bt = FromR(in.str(), ""), th = FromR(in.str(), "thurstone");
  size_t at = 0, at_th = 0;
  double worst = 0;
  for (size_t d = 0; d < designs.size(); ++d) {
    const int k = 3 + d % 4, ref = d % k;
    ASSERT_GE(bt.size(), at + 2 * k + 2) << "R printed too little";
    ASSERT_GE(th.size(), at_th + k) << "R printed too little";
    const WinCounts c = FromPairs(k, designs[d]);
    const BradleyTerryFit fit = BradleyTerry(c, {.reference = ref});
    ASSERT_EQ(fit.status, BradleyTerryStatus::kConverged) << fit.BriefReport();
    const ThurstoneScale t = ThurstoneCaseV(c, ref);
    for (int i = 0; i < k; ++i, at += 2) {
      EXPECT_NEAR(fit.log_worth[i], bt[at], 1e-6) << "design " << d << ", " << i;
      EXPECT_NEAR(fit.se[i], bt[at + 1], 1e-6) << "design " << d << ", " << i;
      EXPECT_NEAR(t.scale[i], th[at_th++], 1e-9) << "design " << d << ", " << i;
      worst =
          std::max({worst, std::abs(fit.log_worth[i] - bt[at]), std::abs(fit.se[i] - bt[at + 1])});
    }
    EXPECT_NEAR(fit.log_likelihood + LogChooseSum(designs[d]), bt[at], 1e-6) << d;
    EXPECT_NEAR(fit.deviance, bt[at + 1], 1e-6) << d;
    at += 2;
  }
  EXPECT_EQ(at, bt.size());
  std::printf("largest difference from BTm (lambda, SE): %.3g\n", worst);
}

}  // namespace
}  // namespace facestudy::stats
