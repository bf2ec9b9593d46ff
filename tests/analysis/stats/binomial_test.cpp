// The exact binomial interval and test against R 4.2.2's binom.test (base R): known
// answers from tests/tools/binom_reference.R, a live comparison on new cases when Rscript
// runs (skipped with a message otherwise), and the property that defines Clopper-Pearson:
// each end is the proportion at which the observed count sits exactly on alpha / 2.
#include "analysis/stats/binomial.h"
#include "tests/analysis/stats/r_reference.h"

#include <gtest/gtest.h>

#include <boost/math/distributions/binomial.hpp>
#include <random>
#include <sstream>
#include <vector>

namespace facestudy::stats {
namespace {

struct BinomCase {
  int x, n;
  double p0, conf, low, high, p_two, p_greater, p_less;
};

// Rscript tests/tools/binom_reference.R: "x n p0 conf low high p_two p_greater p_less".
const BinomCase kFromR[] = {
    {7, 10, 0.5, 0.95, 0.34754714994000269, 0.93326048882226553, 0.34375000000000011,
     0.17187500000000006, 0.9453125},
    {0, 12, 0.5, 0.95, 0, 0.26464846939705111, 0.00048828125000000011, 1, 0.00024414062500000005},
    {12, 12, 0.5, 0.95, 0.73535153060294889, 1, 0.00048828125000000011, 0.00024414062500000005, 1},
    {1, 1, 0.5, 0.95, 0.025000000000000022, 1, 1, 0.5, 1},
    {31, 40, 0.5, 0.95, 0.61548832269657749, 0.89160336101592796, 0.00067954825499327853,
     0.00033977412749663927, 0.99990891708512208},
    {3, 25, 0.3, 0.95, 0.025465396647733222, 0.31219030728623542, 0.05071025711690047,
     0.99103947212085752, 0.03324051659084281},
    {17, 20, 0.7, 0.99, 0.55053459326051402, 0.98235736204580526, 0.22041826738070952,
     0.10708680450373091, 0.96451686770153133},
    {0, 1, 0.5, 0.90, 0, 0.94999999999999996, 1, 1, 0.5},
    {523, 1000, 0.5, 0.95, 0.49151401031586889, 0.55435021968353826, 0.1546937064799572,
     0.0773468532399786, 0.93141599736467351},
    {4, 9, 0.25, 0.80, 0.21039623815538128, 0.69903123640678544, 0.24081039428710951,
     0.16572570800781258, 0.95107269287109375},
};

void ExpectAsR(const BinomCase& c) {
  const ProportionInterval ci = ClopperPearson(c.x, c.n, c.conf);
  EXPECT_NEAR(ci.low, c.low, 1e-9) << c.x << " of " << c.n;
  EXPECT_NEAR(ci.high, c.high, 1e-9) << c.x << " of " << c.n;
  EXPECT_NEAR(BinomialTest(c.x, c.n, c.p0, Tail::kTwo), c.p_two, 1e-9) << c.x << " of " << c.n;
  EXPECT_NEAR(BinomialTest(c.x, c.n, c.p0, Tail::kGreater), c.p_greater, 1e-9)
      << c.x << " of " << c.n;
  EXPECT_NEAR(BinomialTest(c.x, c.n, c.p0, Tail::kLess), c.p_less, 1e-9) << c.x << " of " << c.n;
}

TEST(Binomial, EqualsRsBinomTestOnKnownAnswers) {
  for (const BinomCase& c : kFromR) ExpectAsR(c);
}

// The interval inverts the two one-sided tests: at the low end P(X >= x) = alpha / 2, at
// the high end P(X <= x) = alpha / 2.
TEST(Binomial, EachEndPutsTheObservedCountOnHalfAlpha) {
  for (const auto& [x, n] : std::vector<std::pair<int, int>>{{3, 17}, {20, 24}, {50, 100}}) {
    const ProportionInterval ci = ClopperPearson(x, n, 0.95);
    EXPECT_LT(ci.low, static_cast<double>(x) / n);
    EXPECT_GT(ci.high, static_cast<double>(x) / n);
    const boost::math::binomial_distribution<double> at_low(n, ci.low), at_high(n, ci.high);
    EXPECT_NEAR(boost::math::cdf(boost::math::complement(at_low, x - 1)), 0.025, 1e-12);
    EXPECT_NEAR(boost::math::cdf(at_high, x), 0.025, 1e-12);
  }
}

// One-sided intervals give the whole of 1 - confidence to their one end (R's
// binom.test(alternative = "greater")$conf.int is [qbeta(0.05, x, n - x + 1), 1]), and the
// two-sided test at 0.5 is the one the side-bias analysis uses.
TEST(Binomial, OneSidedIntervalsAndTheSideBiasTestAgree) {
  const ProportionInterval g = ClopperPearson(7, 10, 0.95, Tail::kGreater);
  const ProportionInterval two90 = ClopperPearson(7, 10, 0.90);
  EXPECT_NEAR(g.low, two90.low, 1e-14);
  EXPECT_EQ(g.high, 1.0);
  const ProportionInterval l = ClopperPearson(7, 10, 0.95, Tail::kLess);
  EXPECT_EQ(l.low, 0.0);
  EXPECT_NEAR(l.high, two90.high, 1e-14);
  for (int x = 0; x <= 15; ++x)
    EXPECT_NEAR(BinomialTest(x, 15, 0.5), BinomialTestTwoSided(x, 15), 1e-12) << x;
  EXPECT_EQ(BinomialTest(0, 0, 0.5), 1.0);
}

// New cases through R itself (base R: only Rscript is needed), when it is here.
TEST(Binomial, EqualsRsBinomTestOnRandomCasesWhenRIsInstalled) {
  FACESTUDY_REQUIRE_R_PACKAGE("stats", "r-base-core");
  std::mt19937 rng(34);
  std::uniform_int_distribution<int> n_of(1, 300);
  std::uniform_real_distribution<double> p_of(0.05, 0.95);
  std::ostringstream cases;
  for (int k = 0; k < 16; ++k) {
    const int n = n_of(rng);
    cases << std::uniform_int_distribution<int>(0, n)(rng) << " " << n << " "
          << std::to_string(p_of(rng)) << " " << (k % 2 ? 0.95 : 0.9) << "\n";
  }
  std::istringstream r(test::RunRScript("binom_reference.R", cases.str()));
  BinomCase c{};
  int seen = 0;
  while (r >> c.x >> c.n >> c.p0 >> c.conf >> c.low >> c.high >> c.p_two >> c.p_greater >>
         c.p_less) {
    ExpectAsR(c);
    ++seen;
  }
  EXPECT_EQ(seen, 16);
}

}  // namespace
}  // namespace facestudy::stats
