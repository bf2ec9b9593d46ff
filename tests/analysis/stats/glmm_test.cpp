// The logistic mixed model against lme4::glmer(nAGQ = 1) 1.1-31 (Debian 12's r-cran-lme4,
// R 4.2.2): known answers from tests/tools/glmm_reference.R, a live comparison on new
// cases when R and lme4 are installed (skipped with a message otherwise), and the
// properties that hold whatever the reference: the structured Laplace objective equals a
// dense one written out here, its gradient equals central differences of it, the optimum
// is stationary, and the two groups can be swapped.
#include <gtest/gtest.h>

#include <unistd.h>
#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "analysis/stats/glmm.h"
#include "analysis/stats/glmm_laplace.h"
#include "facestudy/common/random.h"
#include "tests/analysis/stats/r_reference.h"

namespace facestudy::stats {
namespace {

// A crossed design: `reps` trials of each participant x item, logit = X beta + u + v with
// X = [1, condition (+-0.5 alternating), a standard normal covariate][:p].
struct Design {
  uint64_t seed;
  int participants, items, reps, p;
  double beta[3], sd1, sd2;
};

GlmmData Simulate(const Design& s) {
  Random gen(s.seed);
  std::vector<double> up(static_cast<size_t>(s.participants)), ue(static_cast<size_t>(s.items));
  for (auto& v : up) v = s.sd1 * gen.Normal();
  for (auto& v : ue) v = s.sd2 * gen.Normal();
  GlmmData d;
  d.levels1 = s.participants, d.levels2 = s.items;
  const char* names[3] = {"intercept", "condition", "covariate"};
  for (int j = 0; j < s.p; ++j) d.x_names.push_back(names[j]);
  std::vector<double> rows;
  for (int a = 0; a < s.participants; ++a)
    for (int e = 0; e < s.items; ++e)
      for (int r = 0; r < s.reps; ++r) {
        const double x[3] = {1, (a + e + r) % 2 ? 0.5 : -0.5, s.p > 2 ? gen.Normal() : 0};
        double eta = up[static_cast<size_t>(a)] + ue[static_cast<size_t>(e)];
        for (int j = 0; j < s.p; ++j) eta += s.beta[j] * x[j], rows.push_back(x[j]);
        d.y.push_back(gen.Uniform() < 1 / (1 + std::exp(-eta)));
        d.group1.push_back(a), d.group2.push_back(e);
      }
  d.X = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      rows.data(), static_cast<Eigen::Index>(d.y.size()), s.p);
  return d;
}

struct Known {
  Design design;
  double loglik, sd1, sd2, beta[3], se[3];
};

// Rscript tests/tools/glmm_reference.R on each design's data (the live test below writes
// them and prints R's line), R 4.2.2, lme4 1.1-31, bobyqa to rhoend 1e-10.
const Known kFromR[] = {
    // Glmm.RecoversSimulatedParameters' data: 60 x 30 x 8, an interior optimum.
    {{7, 60, 30, 8, 1, {0.5}, 0.6, 0.4},
     -8960.1875929871549,
     0.60294778065171251,
     0.3217742068338138,
     {0.56250241177746618},
     {0.099203845592641615}},
    // The benchmark's shape: 200 participants x 12 items x 4, no true random effects.
    {{25, 200, 12, 4, 1, {0.4}, 0, 0},
     -6461.3041486761022,
     0.016417062846775167,
     0.018614910668572723,
     {0.40509255801668698},
     {0.021565882207314695}},
    // More items than participants, a condition and a covariate.
    {{11, 12, 40, 3, 3, {-0.3, 0.8, 0.4}, 1.0, 0.3},
     -879.55988756481952,
     0.77152936871265843,
     0.34476680398583504,
     {-0.34439042812926229, 0.79147321806667859, 0.35735868686578182},
     {0.23682745090899898, 0.11840843269038998, 0.060256884574867255}},
    // Items simulated without variance: sd2 on the boundary.
    {{2, 30, 6, 5, 2, {0.2, 0.6}, 0.7, 0},
     -606.78576978972023,
     0.48244856824643007,
     5.4993563372530545e-09,
     {0.20878213301684276, 0.36096534981312367},
     {0.11201032326385617, 0.13823147604800912}},
};

void ExpectEqualsR(const GlmmFit& f, const double* r, int p, const std::string& what) {
  EXPECT_NEAR(f.log_likelihood, r[0], 1e-3) << what;
  EXPECT_NEAR(f.sd1, r[1], 1e-3) << what;
  EXPECT_NEAR(f.sd2, r[2], 1e-3) << what;
  for (int j = 0; j < p; ++j) {
    EXPECT_NEAR(f.beta[j], r[3 + 2 * j], 1e-3) << what << ", beta " << j;
    EXPECT_NEAR(f.se[j], r[4 + 2 * j], 1e-3) << what << ", se " << j;
  }
}

TEST(GlmmLme4, EqualsGlmerOnKnownAnswersWithin1e3) {
  for (const Known& k : kFromR) {
    const GlmmFit f = FitLogisticGlmm(Simulate(k.design));
    EXPECT_TRUE(f.converged) << "seed " << k.design.seed;
    double r[9] = {k.loglik, k.sd1, k.sd2};
    for (int j = 0; j < k.design.p; ++j) r[3 + 2 * j] = k.beta[j], r[4 + 2 * j] = k.se[j];
    ExpectEqualsR(f, r, k.design.p, "seed " + std::to_string(k.design.seed));
  }
}

// The same objective, written densely: Newton on b with D = diag(s^2), then
// log p(y | b) - b'D^-1 b / 2 - log det(I + D^1/2 Z'WZ D^1/2) / 2.
double DenseLaplace(const GlmmData& d, const Eigen::VectorXd& x) {
  const int p = static_cast<int>(d.X.cols()), q1 = d.levels1, q = d.levels1 + d.levels2;
  Eigen::VectorXd s(q), b = Eigen::VectorXd::Zero(q);
  s.head(q1).setConstant(x[p]), s.tail(q - q1).setConstant(x[p + 1]);
  const Eigen::VectorXd fixed = d.X * x.head(p);
  double loglik = 0;
  Eigen::MatrixXd H(q, q);
  for (int it = 0; it < 60; ++it) {
    H.setZero();
    Eigen::VectorXd g = -b.cwiseQuotient(s.cwiseAbs2());
    loglik = 0;
    for (size_t i = 0; i < d.y.size(); ++i) {
      const int a = d.group1[i], e = q1 + d.group2[i];
      const double eta = fixed[static_cast<Eigen::Index>(i)] + b[a] + b[e];
      const double mu = 1 / (1 + std::exp(-eta)), w = mu * (1 - mu);
      g[a] += d.y[i] - mu, g[e] += d.y[i] - mu;
      H(a, a) += w, H(e, e) += w, H(a, e) += w, H(e, a) += w;
      loglik += d.y[i] ? -std::log1p(std::exp(-eta)) : -std::log1p(std::exp(eta));
    }
    if (it == 59) break;
    Eigen::MatrixXd Hb = H;
    Hb.diagonal() += s.cwiseAbs2().cwiseInverse();
    b += Hb.ldlt().solve(g);
  }
  Eigen::MatrixXd M = s.asDiagonal() * H * s.asDiagonal();
  M.diagonal().array() += 1;
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  const double logdet = 2 * llt.matrixLLT().diagonal().array().log().sum();
  return loglik - 0.5 * b.cwiseQuotient(s).squaredNorm() - 0.5 * logdet;
}

TEST(GlmmLaplace, EqualsTheDenseObjectiveAndItsGradientTheCentralDifferences) {
  for (const Design& s : {Design{3, 15, 6, 3, 3, {0.2, 0.5, -0.3}, 0.8, 0.5},
                          Design{4, 5, 18, 4, 2, {-0.4, 1.0}, 0.3, 1.2}}) {
    const GlmmData d = Simulate(s);
    GlmmLaplace laplace(d);
    EXPECT_EQ(laplace.cells(),
              s.p > 2 ? s.participants * s.items * s.reps : s.participants * s.items * 2);
    for (const Eigen::Vector4d& point :
         {Eigen::Vector4d(0.1, 0.4, 0.7, 0.3), Eigen::Vector4d(-0.5, 1.2, -0.2, 1.5)}) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(s.p + 2);
      x.head(2) = point.head(2), x.tail(2) = point.tail(2);
      Eigen::VectorXd u = Eigen::VectorXd::Zero(laplace.random_effects()), g;
      const double f = laplace.Evaluate(x, u, &g);
      EXPECT_NEAR(f, DenseLaplace(d, x), 1e-9 * std::abs(f));
      for (int j = 0; j < s.p + 2; ++j) {
        const double h = 1e-5;
        Eigen::VectorXd xp = x, xm = x, up = u, um = u;
        xp[j] += h, xm[j] -= h;
        const double fd =
            (laplace.Evaluate(xp, up, nullptr) - laplace.Evaluate(xm, um, nullptr)) / (2 * h);
        EXPECT_NEAR(g[j], fd, 1e-6 * (1 + std::abs(fd))) << "parameter " << j;
      }
    }
  }
}

TEST(Glmm, OptimumIsStationaryAndSwappingTheGroupsSwapsTheSds) {
  const GlmmData d = Simulate({9, 25, 10, 4, 2, {0.3, 0.7}, 0.9, 0.4});
  const GlmmFit f = FitLogisticGlmm(d);
  ASSERT_TRUE(f.converged);
  GlmmLaplace laplace(d);
  Eigen::VectorXd x(4), u = Eigen::VectorXd::Zero(laplace.random_effects()), g;
  x << f.beta, f.sd1, f.sd2;
  EXPECT_NEAR(laplace.Evaluate(x, u, &g), f.log_likelihood, 1e-9);
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-5);
  GlmmData swapped = d;
  std::swap(swapped.group1, swapped.group2), std::swap(swapped.levels1, swapped.levels2);
  const GlmmFit t = FitLogisticGlmm(swapped);
  EXPECT_NEAR(t.sd1, f.sd2, 1e-6);
  EXPECT_NEAR(t.sd2, f.sd1, 1e-6);
  EXPECT_NEAR(t.log_likelihood, f.log_likelihood, 1e-8);
  EXPECT_NEAR(t.beta[1], f.beta[1], 1e-6);
  EXPECT_NEAR(t.se[1], f.se[1], 1e-6);
}

TEST(Glmm, SeparatedDataReportNoConvergence) {
  GlmmData d = Simulate({2, 10, 4, 3, 1, {0.5}, 0.5, 0.5});
  for (int& y : d.y) y = 1;
  const GlmmFit f = FitLogisticGlmm(d);
  EXPECT_FALSE(f.converged);
  EXPECT_GT(f.beta[0], 5);
}

// `d` as tests/tools/glmm_reference.R reads it; R's line for it, empty on failure.
std::string RunR(const GlmmData& d) {
  std::string in = std::to_string(d.y.size()) + " " + std::to_string(d.X.cols()) + " " +
                   std::to_string(d.levels1) + " " + std::to_string(d.levels2) + "\n";
  in += test::CaseRows(d.y, d.group1, d.group2, d.X);
  return test::RunRScript("glmm_reference.R", in);
}

// The known answers' designs and new random ones through R itself, when it is here. R's
// line for each known design is printed, to regenerate kFromR.
TEST(GlmmLme4, EqualsGlmerOnRandomCasesWhenRIsInstalled) {
  FACESTUDY_REQUIRE_R_PACKAGE("lme4", "r-cran-lme4");
  std::vector<Design> designs;
  for (const Known& k : kFromR) designs.push_back(k.design);
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> participants(15, 50), items(8, 25), reps(3, 6);
  std::uniform_real_distribution<double> beta(-1, 1), sd(0.2, 1.2);
  for (int k = 0; k < 3; ++k)
    designs.push_back({static_cast<uint64_t>(100 + k),
                       participants(rng),
                       items(rng),
                       reps(rng),
                       2,
                       {beta(rng), beta(rng)},
                       sd(rng),
                       sd(rng)});
  for (const Design& s : designs) {
    const GlmmData d = Simulate(s);
    const std::string line = RunR(d);
    std::printf("seed %llu: R %s", static_cast<unsigned long long>(s.seed), line.c_str());
    double r[9] = {};
    int got = 0;
    for (const char* c = line.c_str(); got < 3 + 2 * s.p; ++got) {
      char* end = nullptr;
      r[got] = std::strtod(c, &end);
      if (end == c) break;
      c = end;
    }
    ASSERT_EQ(got, 3 + 2 * s.p) << "R's answer for seed " << s.seed << ": " << line;
    ExpectEqualsR(FitLogisticGlmm(d), r, s.p, "seed " + std::to_string(s.seed));
  }
}

}  // namespace
}  // namespace facestudy::stats
