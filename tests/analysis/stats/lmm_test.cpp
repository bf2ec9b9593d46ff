// The linear mixed model against lme4::lmer(REML = TRUE) 1.1-31 (Debian 12's r-cran-lme4,
// R 4.2.2): known answers from tests/tools/lmer_reference.R, a live comparison on new
// designs when R and lme4 are installed (failed in CI without), and what holds whatever
// the reference: a large simulated study's parameters are recovered, and the criterion is
// lowest at the fit.
#include "analysis/stats/lmm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "facestudy/common/random.h"
#include "tests/analysis/stats/r_reference.h"

namespace facestudy::stats {
namespace {

// Every participant rates every item in every condition once on a 0-100 slider:
// y = 50 + beta[condition] + u + v + e, X = [1, condition dummies].
struct Design {
  uint64_t seed;
  int participants, items, conditions;
  std::vector<double> beta;  // conditions - 1
  double sd1, sd2, sd;
};

LmmData Simulate(const Design& s) {
  Random gen(s.seed);
  std::vector<double> up(static_cast<size_t>(s.participants)), ue(static_cast<size_t>(s.items));
  for (auto& v : up) v = s.sd1 * gen.Normal();
  for (auto& v : ue) v = s.sd2 * gen.Normal();
  LmmData d;
  d.levels1 = s.participants, d.levels2 = s.items;
  d.x_names.push_back("intercept");
  for (int c = 1; c < s.conditions; ++c) d.x_names.push_back("condition" + std::to_string(c));
  std::vector<double> y, rows;
  for (int a = 0; a < s.participants; ++a)
    for (int e = 0; e < s.items; ++e)
      for (int c = 0; c < s.conditions; ++c) {
        double v =
            50 + up[static_cast<size_t>(a)] + ue[static_cast<size_t>(e)] + s.sd * gen.Normal();
        rows.push_back(1);
        for (int j = 1; j < s.conditions; ++j) {
          rows.push_back(c == j);
          if (c == j) v += s.beta[static_cast<size_t>(j - 1)];
        }
        y.push_back(v), d.group1.push_back(a), d.group2.push_back(e);
      }
  d.y = Eigen::Map<Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
  d.X = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      rows.data(), static_cast<Eigen::Index>(y.size()), s.conditions);
  return d;
}

void ExpectEqualsR(const LmmFit& f, const std::vector<double>& r, const std::string& what) {
  const size_t p = static_cast<size_t>(f.beta.size());
  ASSERT_EQ(r.size(), 4 + 2 * p) << what;
  EXPECT_NEAR(f.reml_criterion, r[0], 1e-4) << what;
  EXPECT_NEAR(f.sd1, r[1], 1e-4) << what;
  EXPECT_NEAR(f.sd2, r[2], 1e-4) << what;
  EXPECT_NEAR(f.sd_residual, r[3], 1e-4) << what;
  for (size_t j = 0; j < p; ++j) {
    EXPECT_NEAR(f.beta[static_cast<Eigen::Index>(j)], r[4 + 2 * j], 1e-4) << what << ", beta " << j;
    EXPECT_NEAR(f.se[static_cast<Eigen::Index>(j)], r[5 + 2 * j], 1e-4) << what << ", se " << j;
  }
}

std::string RunR(const LmmData& d) {
  std::string in = std::to_string(d.y.size()) + " " + std::to_string(d.X.cols()) + " " +
                   std::to_string(d.levels1) + " " + std::to_string(d.levels2) + "\n";
  char b[64];
  for (Eigen::Index i = 0; i < d.y.size(); ++i) {
    std::snprintf(b, sizeof b, "%.17g", d.y[i]);
    in += std::string(b) + " " + std::to_string(d.group1[static_cast<size_t>(i)]) + " " +
          std::to_string(d.group2[static_cast<size_t>(i)]);
    for (Eigen::Index j = 0; j < d.X.cols(); ++j) in += d.X(i, j) != 0 ? " 1" : " 0";
    in += "\n";
  }
  return test::RunRScript("lmer_reference.R", in);
}

struct Known {
  Design design;
  const char* r_line;
};

// Rscript tests/tools/lmer_reference.R on each design's data (the live test prints R's
// line), R 4.2.2, lme4 1.1-31, bobyqa to rhoend 1e-12.
const Known kFromR[] = {
    // 30 participants x 10 items x 3 conditions.
    {{5, 30, 10, 3, {8, -4}, 10, 5, 12},
     "7097.8462629146215 8.6754734663194704 3.5664333123609495 "
     "11.833362347352342 50.669281296702593 2.0609465950038466 "
     "8.5571194974674771 0.966189989749208 -2.3449151523221365 "
     "0.96618998974920789"},
    // 20 x 6 x 4, items of little variance.
    {{6, 20, 6, 4, {2, 6, -3}, 6, 1, 15},
     "3943.4963911716313 5.1083535456434666 1.412724228331415 "
     "14.478942255338232 49.324950270916553 1.8396721162194456 "
     "5.6391508331845097 1.869223407520795 7.9948299226491191 "
     "1.869223407520795 -3.4293738186431817 1.869223407520795"},
};

TEST(LmmLme4, EqualsLmerOnKnownAnswersWithin1e4) {
  for (const Known& k : kFromR) {
    const LmmFit f = FitLmm(Simulate(k.design));
    EXPECT_TRUE(f.converged) << "seed " << k.design.seed;
    ExpectEqualsR(f, test::ParseNumbers(k.r_line), "seed " + std::to_string(k.design.seed));
  }
}

TEST(LmmLme4, EqualsLmerOnRandomDesignsWhenRIsInstalled) {
  FACESTUDY_REQUIRE_R_PACKAGE("lme4", "r-cran-lme4");
  std::vector<Design> designs;
  for (const Known& k : kFromR) designs.push_back(k.design);
  std::mt19937 rng(29);
  std::uniform_int_distribution<int> participants(10, 40), items(4, 15), conditions(2, 5);
  std::uniform_real_distribution<double> beta(-10, 10), sd(1, 12);
  for (int k = 0; k < 3; ++k) {
    Design s{static_cast<uint64_t>(300 + k),
             participants(rng),
             items(rng),
             conditions(rng),
             {},
             sd(rng),
             sd(rng),
             sd(rng)};
    for (int c = 1; c < s.conditions; ++c) s.beta.push_back(beta(rng));
    designs.push_back(s);
  }
  for (const Design& s : designs) {
    const LmmData d = Simulate(s);
    const std::string line = RunR(d);
    std::printf("seed %llu: R %s", static_cast<unsigned long long>(s.seed), line.c_str());
    ExpectEqualsR(FitLmm(d), test::ParseNumbers(line), "seed " + std::to_string(s.seed));
  }
}

TEST(LmmLme4, RecoversASimulatedStudyAndTheCriterionIsLowestThere) {
  const Design s{7, 100, 12, 6, {5, -3, 10, -8, 2}, 8, 4, 10};
  const LmmData d = Simulate(s);
  const LmmFit f = FitLmm(d);
  ASSERT_TRUE(f.converged);
  EXPECT_NEAR(f.beta[0], 50, 4);
  for (size_t j = 0; j < s.beta.size(); ++j)
    EXPECT_NEAR(f.beta[static_cast<Eigen::Index>(j) + 1], s.beta[j],
                4 * f.se[static_cast<Eigen::Index>(j) + 1]);
  EXPECT_NEAR(f.sd_residual, 10, 0.5);
  EXPECT_NEAR(f.sd1, 8, 2);
  const double t1 = f.sd1 / f.sd_residual, t2 = f.sd2 / f.sd_residual;
  for (double dt : {-0.01, 0.01}) {
    EXPECT_GT(LmmRemlCriterion(d, t1 + dt, t2), f.reml_criterion);
    EXPECT_GT(LmmRemlCriterion(d, t1, t2 + dt), f.reml_criterion);
  }
}

}  // namespace
}  // namespace facestudy::stats
