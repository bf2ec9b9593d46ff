#pragma once
// Logistic mixed-effects regression with two crossed random intercepts (participants and
// items), fitted by maximum likelihood with the Laplace approximation of the integral
// over the random effects, as lme4::glmer(nAGQ = 1) does:
//   logit P(y = 1) = X beta + u[group1] + v[group2],  u ~ N(0, s1^2), v ~ N(0, s2^2).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace facestudy::stats {

struct GlmmData {
  std::vector<int> y;                // 0/1, one per trial
  Eigen::MatrixXd X;                 // trials x p fixed-effect design (first column 1)
  std::vector<std::string> x_names;  // p names
  std::vector<int> group1, group2;   // 0-based levels per trial
  int levels1 = 0, levels2 = 0;
};

struct GlmmFit {
  std::vector<std::string> names;
  Eigen::VectorXd beta, se, z, p;  // Wald tests, two-tailed
  double sd1 = 0, sd2 = 0;         // random-intercept standard deviations (logit scale)
  double log_likelihood = 0;       // Laplace approximation at the optimum
  int evaluations = 0;
  bool converged = false;
};

GlmmFit FitLogisticGlmm(const GlmmData& data);

}  // namespace facestudy::stats
