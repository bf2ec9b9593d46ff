// JZS Bayes factors against R's BayesFactor 0.9.12-4.4 (Debian 12's r-cran-bayesfactor):
// known answers from tests/tools/bayes_factor_reference.R, a live comparison on new cases
// when R and BayesFactor are installed (skipped with a message otherwise), and the
// properties that hold whatever the reference: symmetry in t, BF+0 + BF-0 = 2 BF10, and
// evidence that grows with |t|.
#include "analysis/stats/bayes_factor.h"
#include "tests/analysis/stats/r_reference.h"

#include <gtest/gtest.h>

#include <boost/math/distributions/non_central_t.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace facestudy::stats {
namespace {

struct Known {
  double t;
  int n;
  double bf10, bf_plus0;
};

// Rscript tests/tools/bayes_factor_reference.R, R 4.2.2, BayesFactor 0.9.12-4.4.
const Known kFromR[] = {
    {2.1, 20, 1.404597228530353, 2.7227776095262759},
    {0.5, 20, 0.25998263524303278, 0.35350933774801468},
    {-1.2, 20, 0.43574609701959799, 0.11724906196387862},
    {4.5, 12, 43.755819855687051, 87.42604104117575},
    {0, 30, 0.19438476755044151, 0.1943847675504416},
    {1.8, 5, 1.0483262636408006, 1.8974132350473882},
    {-3, 8, 3.8163932131228879, 0.1284416724726819},
    {3.2, 19, 9.3618939446824765, 18.652869829998064},
    {1, 2, 0.72996485396515132, 1.1082216543667203},
};

TEST(JzsBayesFactor, EqualsRsBayesFactorWithin1e4Relative) {
  for (const Known& k : kFromR) {
    const JzsBayesFactor b = JzsOneSample(k.t, k.n);
    EXPECT_NEAR(b.bf10 / k.bf10, 1, 1e-4) << "t " << k.t << ", n " << k.n;
    EXPECT_NEAR(b.bf_plus0 / k.bf_plus0, 1, 1e-4) << "t " << k.t << ", n " << k.n;
  }
}

TEST(JzsBayesFactor, IsSymmetricSplitsIntoItsHalvesAndGrowsWithT) {
  double last = 0;
  for (double t : {0.0, 0.5, 1.0, 2.0, 3.0, 5.0, 8.0, 15.0}) {
    const JzsBayesFactor p = JzsOneSample(t, 24), m = JzsOneSample(-t, 24);
    EXPECT_NEAR(p.bf10 / m.bf10, 1, 1e-9) << t;
    EXPECT_NEAR(p.bf_plus0 / m.bf_minus0, 1, 1e-6) << t;
    EXPECT_NEAR((p.bf_plus0 + p.bf_minus0) / (2 * p.bf10), 1, 1e-9) << t;
    EXPECT_GT(p.bf10, last) << t;
    last = p.bf10;
  }
  // A huge t stays finite on the log scale; its directional factor is twice BF10.
  const JzsBayesFactor big = JzsOneSample(40, 30);
  EXPECT_TRUE(std::isfinite(big.bf10));
  EXPECT_GT(big.bf10, 1e20);
  EXPECT_NEAR(big.bf_plus0 / big.bf10, 2, 1e-6);
  // A wider prior spreads the alternative: less evidence for a null-ish t.
  EXPECT_LT(JzsOneSample(0.3, 20, 1.0).bf10, JzsOneSample(0.3, 20).bf10);
}

// Where R's BayesFactor prints "t is large; approximation invoked" (the demo's Agreement
// Yes, t = -6.245 on 19 participants) its BF+0 is 0.0213; the exact value is the integral
// of the noncentral t likelihood over the half-Cauchy prior, computed here independently
// of the code under test (0.05467; R's BF10 there, 3108.578, still agrees within 1e-7).
TEST(JzsBayesFactor, DirectionalEqualsTheNoncentralTIntegralWhereRApproximates) {
  for (const auto& [t, n] :
       {std::pair{-6.2449979983983992, 19}, std::pair{5.5, 12}, std::pair{-1.7, 30}}) {
    const double r = kJzsMediumScale, pi = 3.14159265358979323846;
    auto likelihood = [&](double delta) {
      return boost::math::pdf(boost::math::non_central_t(n - 1, delta * std::sqrt(double(n))), t);
    };
    // delta = r tan(theta): the half-Cauchy prior becomes 2 dtheta / pi on (0, pi/2).
    const double plus = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
        [&](double th) { return 2 * likelihood(r * std::tan(th)) / pi; }, 0.0, pi / 2 - 1e-9, 15,
        1e-13);
    const double null = boost::math::pdf(boost::math::students_t(n - 1), t);
    EXPECT_NEAR(JzsOneSample(t, n).bf_plus0 / (plus / null), 1, 1e-7) << "t " << t << ", n " << n;
  }
  EXPECT_NEAR(JzsOneSample(-6.2449979983983992, 19).bf10 / 3108.5781242639819, 1, 1e-6);
}

TEST(JzsBayesFactor, UndefinedInputsGiveNaN) {
  EXPECT_TRUE(std::isnan(JzsOneSample(NAN, 10).bf10));
  EXPECT_TRUE(std::isnan(JzsOneSample(INFINITY, 10).bf_plus0));
  EXPECT_TRUE(std::isnan(JzsOneSample(1.0, 1).bf10));
  EXPECT_TRUE(std::isnan(JzsOneSample(1.0, 10, 0).bf10));
}

// New cases through R itself, when it is here.
TEST(JzsBayesFactor, EqualsRsBayesFactorOnRandomCasesWhenRIsInstalled) {
  FACESTUDY_REQUIRE_R_PACKAGE("BayesFactor", "r-cran-bayesfactor");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> t_of(-5, 5);
  std::uniform_int_distribution<int> n_of(3, 60);
  std::ostringstream cases;
  std::vector<std::pair<double, int>> in;
  for (int k = 0; k < 12; ++k) {
    in.emplace_back(t_of(rng), n_of(rng));
    cases << std::to_string(in.back().first) << " " << in.back().second << "\n";
  }
  std::istringstream r(test::RunRScript("bayes_factor_reference.R", cases.str()));
  double t = 0, bf10 = 0, bfp = 0;
  int n = 0, seen = 0;
  while (r >> t >> n >> bf10 >> bfp) {
    const JzsBayesFactor b = JzsOneSample(t, n);
    EXPECT_NEAR(b.bf10 / bf10, 1, 1e-4) << "t " << t << ", n " << n;
    EXPECT_NEAR(b.bf_plus0 / bfp, 1, 1e-4) << "t " << t << ", n " << n;
    ++seen;
  }
  EXPECT_EQ(seen, 12);
}

}  // namespace
}  // namespace facestudy::stats
