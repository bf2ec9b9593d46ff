#pragma once
// The linear mixed model of continuous ratings (a 0-100 slider's) with two crossed random
// intercepts (participants and items), fitted by restricted maximum likelihood as
// lme4::lmer(REML = TRUE) does:
//   y = X beta + u[group1] + v[group2] + e,  u ~ N(0, s1^2), v ~ N(0, s2^2), e ~ N(0, s^2).
// lmer's profiled REML criterion, with relative sds t1 = s1 / s, t2 = s2 / s and
// Lambda = diag(t1 on group 1's levels, t2 on group 2's):
//   d(t) = log det(L_Z)^2 + log det(L_X)^2 + (n - p) (1 + log(2 pi r^2 / (n - p))),
//   L_Z L_Z' = Lambda Z'Z Lambda + I,  L_X L_X' = X'X - X'Z Lambda (L_Z L_Z')^-1 Lambda Z'X,
//   r^2 = |y - X beta - Z Lambda u|^2 + |u|^2 at the joint solution (u, beta),
// minimised over t1, t2 >= 0; s^2 = r^2 / (n - p), and beta's covariance is
// s^2 (L_X L_X')^-1 (lmer's vcov). X holds the intercept where the model has one. Dense in
// levels1 + levels2: for studies of up to a few hundred participants and items.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace facestudy::stats {

struct LmmData {
  Eigen::VectorXd y;                 // n responses
  Eigen::MatrixXd X;                 // n x p, full column rank
  std::vector<std::string> x_names;  // p
  std::vector<int> group1, group2;   // 0-based levels per response
  int levels1 = 0, levels2 = 0;      // >= 1 each
};

struct LmmFit {
  std::vector<std::string> names;  // p
  Eigen::VectorXd beta, se, t;     // p each (t = beta / se; no df: lmer gives none)
  double sd1 = 0, sd2 = 0, sd_residual = 0;
  double reml_criterion = 0;  // d at the optimum (lmer's "REML criterion at convergence")
  bool converged = false;
};

// d(t1, t2) as above (t1, t2 >= 0), with beta, its covariance and s^2 when asked.
double LmmRemlCriterion(const LmmData& d, double t1, double t2, Eigen::VectorXd* beta = nullptr,
                        Eigen::MatrixXd* cov = nullptr, double* sigma2 = nullptr);

// Minimises d over t1, t2 >= 0 (Nelder-Mead on |t|, from (1, 1), to a tolerance of 1e-10 in
// d), then beta, its standard errors and the sds at the optimum. Asserts the shapes.
LmmFit FitLmm(const LmmData& d);

}  // namespace facestudy::stats
