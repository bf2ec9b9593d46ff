// The one-sample (and so the paired) t test with each alternative against R 4.2.2's
// t.test (base R): known answers from tests/tools/t_test_reference.R within 1e-9, and a
// live comparison on new samples when Rscript runs (skipped with a message otherwise).
#include "analysis/stats/tests.h"
#include "tests/analysis/stats/r_reference.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace facestudy::stats {
namespace {

struct TCase {
  double mu;
  std::vector<double> x;
  double t, df, p_two, p_greater, p_less;
};

void ExpectAsR(const TCase& c) {
  const OneSampleT two = OneSampleTTest(c.x, c.mu, Tail::kTwo, 0);
  EXPECT_NEAR(two.t, c.t, 1e-9);
  EXPECT_EQ(two.df, c.df);
  EXPECT_NEAR(two.p, c.p_two, 1e-9);
  EXPECT_NEAR(OneSampleTTest(c.x, c.mu, Tail::kGreater, 0).p, c.p_greater, 1e-9);
  EXPECT_NEAR(OneSampleTTest(c.x, c.mu, Tail::kLess, 0).p, c.p_less, 1e-9);
}

// Rscript tests/tools/t_test_reference.R: "mu x1 .. xn" in, "t df p_two p_greater p_less"
// out. The first is Student's sleep data (drug 1), the next two participants' proportions
// preferring a condition (above and below 0.5), the last a small sample near mu.
TEST(TTestTails, EqualsRsTTestOnKnownAnswers) {
  const TCase cases[] = {
      {0,
       {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0},
       1.3257101407138212,
       9,
       0.2175977800684489,
       0.10879889003422445,
       0.89120110996577551},
      {0.5,
       {0.75, 0.5, 0.625, 0.875, 0.5, 0.375, 0.75, 0.625},
       2.1602468994692869,
       7,
       0.067583293823369847,
       0.033791646911684924,
       0.9662083530883151},
      {0.5,
       {0.25, 0.375, 0.5, 0.125, 0.5, 0.625},
       -1.386750490563073,
       5,
       0.2241632761229061,
       0.8879183619385469,
       0.11208163806145305},
      {1,
       {1.02, 0.98, 1.05, 1.01},
       1.039230484541334,
       3,
       0.37509659647492039,
       0.18754829823746019,
       0.81245170176253978},
  };
  for (const TCase& c : cases) ExpectAsR(c);
}

TEST(TTestTails, EqualsRsTTestOnRandomSamplesWhenRIsInstalled) {
  FACESTUDY_REQUIRE_R_PACKAGE("stats", "r-base-core");
  std::mt19937 rng(34);
  std::uniform_int_distribution<int> n_of(2, 40);
  std::normal_distribution<double> value(0.55, 0.2);
  std::vector<TCase> in;
  std::ostringstream text;
  for (int k = 0; k < 12; ++k) {
    TCase c{0.5, {}, 0, 0, 0, 0, 0};
    text << "0.5";
    for (int i = n_of(rng); i > 0; --i) {
      // As text with 17 digits, so that R reads exactly the doubles tested here.
      std::ostringstream v;
      v.precision(17);
      v << value(rng);
      c.x.push_back(std::stod(v.str()));
      text << " " << v.str();
    }
    text << "\n";
    in.push_back(c);
  }
  std::istringstream r(test::RunRScript("t_test_reference.R", text.str()));
  size_t seen = 0;
  for (TCase c; seen < in.size() && (r >> c.t >> c.df >> c.p_two >> c.p_greater >> c.p_less);) {
    c.mu = in[seen].mu, c.x = in[seen].x;
    ExpectAsR(c);
    ++seen;
  }
  EXPECT_EQ(seen, in.size());
}

}  // namespace
}  // namespace facestudy::stats
