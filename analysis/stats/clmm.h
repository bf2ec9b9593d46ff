#pragma once
// The cumulative link mixed model of ordinal ratings (an ACR's 5 points, a DCR's), with
// the logit link and two crossed random intercepts (participants and items), fitted by
// maximum likelihood with the Laplace approximation, as R's ordinal::clmm(link = "logit",
// nAGQ = 1) does:
//   logit P(y <= k) = theta_k - (X beta + u[group1] + v[group2]),  k = 1 .. K - 1,
//   u ~ N(0, s1^2), v ~ N(0, s2^2),
// theta_1 < ... < theta_{K-1} the thresholds; a positive beta moves ratings up. X has no
// intercept (the thresholds hold it). No random slopes, no other links, no nominal or
// scale effects.
//
// The Laplace objective at (theta, beta, s1, s2), with b = (u / s1, v / s2) ~ N(0, I):
//   F = h(b*) - log det(-H(b*)) / 2,  h(b) = sum_n log P(y_n | b) - |b|^2 / 2,
// b* the mode of h (Newton's method), H its Hessian in b there (dense: levels1 + levels2
// square).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace facestudy::stats {

struct OrdinalData {
  std::vector<int> y;                // 1 .. categories, one per rating
  int categories = 0;                // K >= 2; every category 1 .. K need not occur
  Eigen::MatrixXd X;                 // ratings x p fixed effects, no intercept (p may be 0)
  std::vector<std::string> x_names;  // p names
  std::vector<int> group1, group2;   // 0-based levels per rating
  int levels1 = 0, levels2 = 0;      // >= 1 each
};

struct ClmmFit {
  Eigen::VectorXd thresholds, threshold_se;  // K - 1 each
  std::vector<std::string> names;            // p, from x_names
  Eigen::VectorXd beta, se, z, p;            // p each; Wald tests, two-tailed
  double sd1 = 0, sd2 = 0;    // random-intercept standard deviations (logit scale), >= 0
  double log_likelihood = 0;  // the Laplace approximation at the optimum (natural log)
  int evaluations = 0;        // of the Laplace objective
  bool converged = false;     // false: the optimiser stopped without meeting its tolerance
};

// The Laplace log-likelihood F at thresholds `theta` (K - 1, increasing), `beta` (p) and
// the sds s1, s2 (either sign: F is even in each); `b` (levels1 + levels2) starts the inner
// Newton iteration and returns its mode. -inf where the thresholds do not increase.
double ClmmLaplace(const OrdinalData& d, const Eigen::VectorXd& theta, const Eigen::VectorXd& beta,
                   double s1, double s2, Eigen::VectorXd& b);

// Maximises F by quasi-Newton steps (BFGS on central-difference gradients, the thresholds
// kept in order by optimising the first and the logs of the gaps), from the thresholds of
// the ratings' cumulative shares, beta = 0 and s1 = s2 = 0.5; the standard errors of the
// thresholds and beta from the inverse of F's central-difference Hessian over all
// parameters at the optimum (as clmm's vcov with Hess = TRUE), from the thresholds' and
// beta's block alone where a sd is 0 and the full one is singular. Asserts the shapes;
// every y within 1 .. categories.
ClmmFit FitClmm(const OrdinalData& data);

}  // namespace facestudy::stats
