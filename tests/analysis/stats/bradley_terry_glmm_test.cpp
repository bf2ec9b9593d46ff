// Bradley-Terry worths with participant and item random intercepts against lme4::glmer
// (nAGQ = 1) 1.1-31 (Debian 12's r-cran-lme4, R 4.2.2): known answers from
// tests/tools/bt_glmm_reference.R, which builds the worth-difference design itself, a live
// comparison when R and lme4 are installed (skipped with a message otherwise), and the
// properties that hold whatever the reference: at sds 0 the objective is the pooled
// Bradley-Terry likelihood, stationary at its worths; worths near the pooled fit when
// nothing varies; a change of reference shifts the worths; the ranking's wiring.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/report/ranking_report.h"
#include "analysis/stats/bradley_terry_glmm.h"
#include "analysis/stats/glmm_laplace.h"
#include "analysis/stats/paired_comparison.h"
#include "analysis/study/condition_ranking.h"
#include "facestudy/common/random.h"
#include "tests/analysis/stats/r_reference.h"

namespace facestudy::stats {
namespace {

// Every participant x item x unordered pair, `reps` times, in a random order of the two;
// logit P(a preferred) = worth[a] - worth[b] + u[participant] + v[item].
struct Design {
  uint64_t seed;
  int K, participants, items, reps;
  double worth[4], sd_participant, sd_item;
};

std::vector<ItemComparison> Simulate(const Design& s) {
  Random gen(s.seed);
  std::vector<double> u(static_cast<size_t>(s.participants)), v(static_cast<size_t>(s.items));
  for (double& x : u) x = s.sd_participant * gen.Normal();
  for (double& x : v) x = s.sd_item * gen.Normal();
  std::vector<ItemComparison> out;
  for (int p = 0; p < s.participants; ++p)
    for (int e = 0; e < s.items; ++e)
      for (int i = 0; i < s.K; ++i)
        for (int j = i + 1; j < s.K; ++j)
          for (int r = 0; r < s.reps; ++r) {
            ItemComparison c{p, e, i, j, false};
            if (gen.Uniform() < 0.5) std::swap(c.condition_a, c.condition_b);
            const double eta = s.worth[c.condition_a] - s.worth[c.condition_b] +
                               u[static_cast<size_t>(p)] + v[static_cast<size_t>(e)];
            c.chose_a = gen.Uniform() < 1 / (1 + std::exp(-eta));
            out.push_back(c);
          }
  return out;
}

std::vector<std::string> Names(int K) {
  std::vector<std::string> names;
  for (int k = 0; k < K; ++k) names.push_back(std::string(1, static_cast<char>('A' + k)));
  return names;
}

BradleyTerryGlmmFit Fit(const Design& s, const std::vector<ItemComparison>& c, int ref = 0) {
  BradleyTerryGlmmOptions o;
  o.reference = ref;
  return BradleyTerryGlmm(Names(s.K), s.participants, s.items, c, o);
}

struct Known {
  Design design;
  double r[9];  // R's line: loglik, sd_participant, sd_item, then worth and se per k >= 1
};

// Rscript tests/tools/bt_glmm_reference.R on each design's trials (the live test below
// writes them and prints R's line), R 4.2.2, lme4 1.1-31, bobyqa to rhoend 1e-10.
const Known kFromR[] = {
    // Three conditions, both random intercepts interior:
    // glmer(chose_a ~ 0 + d_B + d_C + (1 | participant) + (1 | item), binomial).
    {{5, 3, 40, 10, 2, {0, 0.5, -0.3}, 0.6, 0.4},
     {-1541.2860400188306, 0.45163529122585178, 0.38090488049595506, 0.43264592369931454,
      0.062353442837567483, -0.34583531416459923, 0.061948016998289702}},
    // Four conditions, the benchmark's pairs, items without variance (sd on the boundary).
    {{8, 4, 30, 8, 1, {0, 0.4, 0.9, -0.2}, 0.5, 0},
     {-914.34076822697602, 0.53377357478664966, 9.9923510419713756e-11, 0.37979832898983223,
      0.097783960086549687, 0.72818773129071257, 0.10020975449497094, -0.31570094509968777,
      0.098532571984699821}},
};

// Returns the largest difference over the sds, worths and SEs.
double ExpectEqualsR(const BradleyTerryGlmmFit& f, const double* r, int K,
                     const std::string& what) {
  double most = std::max(std::abs(f.sd_participant - r[1]), std::abs(f.sd_item - r[2]));
  for (int k = 1; k < K; ++k)
    most =
        std::max({most, std::abs(f.log_worth[k] - r[1 + 2 * k]), std::abs(f.se[k] - r[2 + 2 * k])});
  EXPECT_TRUE(f.converged) << what;
  EXPECT_NEAR(f.log_likelihood, r[0], 1e-3) << what;
  EXPECT_NEAR(f.sd_participant, r[1], 1e-3) << what;
  EXPECT_NEAR(f.sd_item, r[2], 1e-3) << what;
  EXPECT_EQ(f.log_worth[0], 0) << what;
  for (int k = 1; k < K; ++k) {
    EXPECT_NEAR(f.log_worth[k], r[1 + 2 * k], 1e-3) << what << ", worth " << k;
    EXPECT_NEAR(f.se[k], r[2 + 2 * k], 1e-3) << what << ", se " << k;
  }
  return most;
}

TEST(BradleyTerryGlmmLme4, EqualsGlmerOnKnownAnswersWithin1e3) {
  for (const Known& k : kFromR) {
    const BradleyTerryGlmmFit f = Fit(k.design, Simulate(k.design));
    ExpectEqualsR(f, k.r, k.design.K, "seed " + std::to_string(k.design.seed));
    for (int j = 0; j < k.design.K; ++j) {
      EXPECT_NEAR(f.ci_low[j], f.log_worth[j] - 1.959963984540054 * f.se[j], 1e-12);
      EXPECT_NEAR(f.ci_high[j], f.log_worth[j] + 1.959963984540054 * f.se[j], 1e-12);
    }
  }
}

// The trials as tests/tools/bt_glmm_reference.R reads them; R's line for them.
std::string RunR(const Design& s, const std::vector<ItemComparison>& c) {
  std::string in = std::to_string(s.K) + " " + std::to_string(s.participants) + " " +
                   std::to_string(s.items) + "\n";
  for (const ItemComparison& t : c)
    in += std::to_string(t.participant) + " " + std::to_string(t.item) + " " +
          std::to_string(t.condition_a) + " " + std::to_string(t.condition_b) + " " +
          (t.chose_a ? "1" : "0") + "\n";
  return test::RunRScript("bt_glmm_reference.R", in);
}

// The known designs and a new one through R itself, when it is here; R's line for each is
// printed, to regenerate kFromR.
TEST(BradleyTerryGlmmLme4, EqualsGlmerOnNewCasesWhenRIsInstalled) {
  FACESTUDY_REQUIRE_R_PACKAGE("lme4", "r-cran-lme4");
  std::vector<Design> designs;
  for (const Known& k : kFromR) designs.push_back(k.design);
  designs.push_back({31, 3, 25, 15, 2, {0, -0.6, 0.2}, 0.9, 0.7});
  double most = 0;
  for (const Design& s : designs) {
    const std::vector<ItemComparison> c = Simulate(s);
    const std::string line = RunR(s, c);
    std::printf("seed %llu: R %s", static_cast<unsigned long long>(s.seed), line.c_str());
    double r[9] = {};
    int got = 0;
    for (const char* p = line.c_str(); got < 1 + 2 * s.K; ++got) {
      char* end = nullptr;
      r[got] = std::strtod(p, &end);
      if (end == p) break;
      p = end;
    }
    ASSERT_EQ(got, 1 + 2 * s.K) << "R's answer for seed " << s.seed << ": " << line;
    most = std::max(most, ExpectEqualsR(Fit(s, c), r, s.K, "seed " + std::to_string(s.seed)));
  }
  std::printf("largest difference from glmer (sds, worths, SEs): %.3g\n", most);
}

WinCounts Counts(const Design& s, const std::vector<ItemComparison>& c) {
  std::vector<Comparison> w;
  for (const ItemComparison& t : c)
    w.push_back(t.chose_a ? Comparison{t.participant, t.condition_a, t.condition_b}
                          : Comparison{t.participant, t.condition_b, t.condition_a});
  return CountWins(Names(s.K), s.participants, w);
}

// At sds 0 the Laplace objective is the pooled Bradley-Terry log-likelihood, and its
// gradient in the worths vanishes at the pooled MLE: the GLMM nests BTm.
TEST(BradleyTerryGlmm, AtZeroSdsIsThePooledLikelihoodStationaryAtItsWorths) {
  const Design s{12, 4, 20, 6, 1, {0, 0.3, -0.5, 0.8}, 0.5, 0.5};
  const std::vector<ItemComparison> c = Simulate(s);
  const BradleyTerryFit bt = BradleyTerry(Counts(s, c));
  ASSERT_EQ(bt.status, BradleyTerryStatus::kConverged);
  GlmmLaplace laplace(BradleyTerryGlmmDesign(Names(s.K), s.participants, s.items, c, 0));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(s.K + 1), g;
  x.head(s.K - 1) = bt.log_worth.tail(s.K - 1);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(laplace.random_effects());
  EXPECT_NEAR(laplace.Evaluate(x, u, &g), bt.log_likelihood, 1e-9 * std::abs(bt.log_likelihood));
  EXPECT_LT(g.head(s.K - 1).cwiseAbs().maxCoeff(), 1e-7);
}

// Simulated without random effects, with the benchmark's 200 participants x 12 items x 6
// pairs, the fitted sds are near 0 (here on the boundary) and the worths and their SEs
// those of the pooled fit.
TEST(BradleyTerryGlmm, WithoutVariationApproachesThePooledFit) {
  const Design s{21, 4, 200, 12, 1, {0, 0.4, -0.3, 0.7}, 0, 0};
  const std::vector<ItemComparison> c = Simulate(s);
  const BradleyTerryFit bt = BradleyTerry(Counts(s, c));
  const BradleyTerryGlmmFit f = Fit(s, c);
  ASSERT_TRUE(f.converged);
  EXPECT_LT(f.sd_participant, 0.1);
  EXPECT_LT(f.sd_item, 0.1);
  std::printf("sds %.4g %.4g, max |worth - pooled| %.3g, max |se - pooled| %.3g\n",
              f.sd_participant, f.sd_item, (f.log_worth - bt.log_worth).cwiseAbs().maxCoeff(),
              (f.se - bt.se).cwiseAbs().maxCoeff());
  EXPECT_LT((f.log_worth - bt.log_worth).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((f.se - bt.se).cwiseAbs().maxCoeff(), 1e-5);
}

// Another reference condition shifts every log-worth by the same amount; the sds, the
// likelihood and the SEs of differences are unchanged.
TEST(BradleyTerryGlmm, ChangingTheReferenceShiftsTheWorths) {
  const Design s{5, 3, 40, 10, 2, {0, 0.5, -0.3}, 0.6, 0.4};
  const std::vector<ItemComparison> c = Simulate(s);
  const BradleyTerryGlmmFit a = Fit(s, c, 0), b = Fit(s, c, 2);
  EXPECT_EQ(b.log_worth[2], 0);
  for (int k = 0; k < s.K; ++k)
    EXPECT_NEAR(b.log_worth[k], a.log_worth[k] - a.log_worth[2], 1e-6) << k;
  EXPECT_NEAR(b.se[0], a.se[2], 1e-5);
  EXPECT_NEAR(b.log_likelihood, a.log_likelihood, 1e-8);
  EXPECT_NEAR(b.sd_participant, a.sd_participant, 1e-6);
  EXPECT_NEAR(b.sd_item, a.sd_item, 1e-6);
}

// RankConditions fits it from the trials (participant and expression as the groups) unless
// told not to, and the ranking's JSON carries it.
TEST(BradleyTerryGlmm, RankingFitsItFromTheTrialsUnlessSkipped) {
  const Design s{5, 3, 40, 10, 2, {0, 0.5, -0.3}, 0.6, 0.4};
  const std::vector<ItemComparison> c = Simulate(s);
  const std::vector<std::string> names = Names(s.K);
  std::vector<study::Trial> trials;
  for (const ItemComparison& t : c) {
    study::Trial r;
    r.participant = "p" + std::to_string(t.participant);
    r.expression = "e" + std::to_string(t.item);
    r.condition_a = names[static_cast<size_t>(t.condition_a)];
    r.condition_b = names[static_cast<size_t>(t.condition_b)];
    r.chose_a = t.chose_a;
    trials.push_back(r);
  }
  study::RankingOptions o;
  o.bootstrap_draws = 10;
  const auto ranked = study::RankConditions(trials, o, names);
  ASSERT_TRUE(ranked && ranked->mixed);
  const BradleyTerryGlmmFit direct = Fit(s, c);
  for (int k = 0; k < s.K; ++k) {
    EXPECT_NEAR(ranked->mixed->log_worth[k], direct.log_worth[k], 1e-9);
    EXPECT_NEAR(ranked->mixed->se[k], direct.se[k], 1e-9);
  }
  EXPECT_NEAR(ranked->mixed->sd_participant, direct.sd_participant, 1e-9);
  const nlohmann::json j = report::RankingJson(*ranked);
  ASSERT_TRUE(j.contains("bradley_terry_mixed"));
  EXPECT_EQ(j["bradley_terry_mixed"]["formula"],
            "chose_a ~ 0 + d_B + d_C + (1 | participant) + (1 | item)");
  EXPECT_EQ(j["bradley_terry_mixed"]["worths"].size(), 3u);
  // The report's worths table: a row "(mixed model)" per condition.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("facestudy_bt_glmm_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  report::Document doc("ranking");
  int files = 0;
  report::AddRankingReport(*ranked, dir, doc, &files);
  std::filesystem::remove_all(dir);
  const std::string md = report::ToMarkdown(doc);
  for (const std::string& name : names)
    EXPECT_NE(md.find(name + " (mixed model)"), std::string::npos) << name;
  EXPECT_NE(md.find("Bradley-Terry GLMM: converged"), std::string::npos);
  o.mixed_model = false;
  const auto skipped = study::RankConditions(trials, o, names);
  ASSERT_TRUE(skipped);
  EXPECT_FALSE(skipped->mixed);
  EXPECT_FALSE(report::RankingJson(*skipped).contains("bradley_terry_mixed"));
}

}  // namespace
}  // namespace facestudy::stats
