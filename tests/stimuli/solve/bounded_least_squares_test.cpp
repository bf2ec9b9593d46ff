#include "stimuli/solve/bounded_least_squares.h"

#include <gtest/gtest.h>

#include "facestudy/common/random.h"

namespace facestudy::solve {
namespace {

struct Problem {
  Eigen::MatrixXd B;
  Eigen::VectorXd d;
};

Problem RandomProblem(int m, int k, uint64_t seed) {
  Random rng(seed);
  Problem p{Eigen::MatrixXd(m, k), Eigen::VectorXd(m)};
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < k; ++j) p.B(i, j) = rng.Normal();
    p.d[i] = rng.Normal();
  }
  return p;
}

TEST(BoundedLs, KktHoldsOnRandomProblemsColdAndWarm) {
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    const Problem p = RandomProblem(60, 17, seed);
    const Eigen::MatrixXd G = p.B.transpose() * p.B;
    const Eigen::VectorXd c = p.B.transpose() * p.d;
    Eigen::VectorXd w = Eigen::VectorXd::Zero(17);
    const auto s = SolveBoundedLs(G, c, w);
    ASSERT_TRUE(s.converged) << seed;
    ASSERT_LT(KktViolation(G, c, w), 1e-9) << seed;
    // Some weights are clamped at zero: the constraint matters in these problems.
    // A warm start from a perturbed nearby solution reaches the same minimiser.
    Eigen::VectorXd warm = (w.array() > 0).select(w.array() + 0.3, 0.0);
    SolveBoundedLs(G, c, warm);
    ASSERT_LT((warm - w).norm(), 1e-8) << seed;
  }
}

TEST(BoundedLs, AgreesWithTheTextbookLawsonHanson) {
  int active_constraints = 0;
  for (uint64_t seed = 1; seed <= 100; ++seed) {
    const Problem p = RandomProblem(40, 10, seed * 7);
    Eigen::VectorXd w = Eigen::VectorXd::Zero(10);
    SolveBoundedLs(p.B.transpose() * p.B, p.B.transpose() * p.d, w);
    const Eigen::VectorXd ref = TextbookNnls(p.B, p.d);
    ASSERT_LT((w - ref).cwiseAbs().maxCoeff(), 1e-9) << seed;
    active_constraints += static_cast<int>((w.array() == 0).count());
  }
  EXPECT_GT(active_constraints, 100);
}

TEST(BoundedLs, UpperBoundIsRespectedAndKkt) {
  for (uint64_t seed = 1; seed <= 100; ++seed) {
    Problem p = RandomProblem(50, 8, seed + 1000);
    p.d *= 5;  // push unconstrained solutions past 1
    const Eigen::MatrixXd G = p.B.transpose() * p.B;
    const Eigen::VectorXd c = p.B.transpose() * p.d;
    Eigen::VectorXd w = Eigen::VectorXd::Zero(8);
    BoundedLsOptions o;
    o.upper = 1.0;
    ASSERT_TRUE(SolveBoundedLs(G, c, w, o).converged);
    ASSERT_LE(w.maxCoeff(), 1.0);
    ASSERT_GE(w.minCoeff(), 0.0);
    ASSERT_LT(KktViolation(G, c, w, 1.0), 1e-9) << seed;
  }
}

TEST(BoundedLs, ExactNonNegativeSolutionIsRecovered) {
  const Problem p = RandomProblem(30, 5, 9);
  const Eigen::VectorXd truth = (Eigen::VectorXd(5) << 0.5, 0.0, 1.5, 0.0, 0.25).finished();
  const Eigen::VectorXd d = p.B * truth;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(5);
  SolveBoundedLs(p.B.transpose() * p.B, p.B.transpose() * d, w);
  EXPECT_LT((w - truth).norm(), 1e-10);
}

TEST(BoundedLs, KktViolationDetectsANonMinimiser) {
  const Problem p = RandomProblem(30, 5, 3);
  const Eigen::MatrixXd G = p.B.transpose() * p.B;
  const Eigen::VectorXd c = p.B.transpose() * p.d;
  EXPECT_GT(KktViolation(G, c, Eigen::VectorXd::Constant(5, 0.7)), 1e-3);
  EXPECT_GT(KktViolation(G, c, Eigen::VectorXd::Constant(5, -0.1)), 0.05);
}

}  // namespace
}  // namespace facestudy::solve
