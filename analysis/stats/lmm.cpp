#include "analysis/stats/lmm.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <numbers>

namespace facestudy::stats {

namespace {

// What the criterion needs of the data, whatever t: Z'Z, Z'X, Z'y, X'X, X'y and y'y.
struct Sums {
  Eigen::MatrixXd ztz, ztx, xtx;
  Eigen::VectorXd zty, xty;
  double yty = 0;
  Eigen::Index n = 0, p = 0;
  int l1 = 0, q = 0;
};

Sums SumsOf(const LmmData& d) {
  Sums s;
  s.n = d.y.size(), s.p = d.X.cols(), s.l1 = d.levels1, s.q = d.levels1 + d.levels2;
  s.ztz = Eigen::MatrixXd::Zero(s.q, s.q), s.ztx = Eigen::MatrixXd::Zero(s.q, s.p);
  s.zty = Eigen::VectorXd::Zero(s.q);
  for (Eigen::Index k = 0; k < s.n; ++k) {
    const int i = d.group1[static_cast<size_t>(k)], j = s.l1 + d.group2[static_cast<size_t>(k)];
    s.ztz(i, i) += 1, s.ztz(j, j) += 1, s.ztz(i, j) += 1, s.ztz(j, i) += 1;
    s.ztx.row(i) += d.X.row(k), s.ztx.row(j) += d.X.row(k);
    s.zty[i] += d.y[k], s.zty[j] += d.y[k];
  }
  s.xtx = d.X.transpose() * d.X, s.xty = d.X.transpose() * d.y, s.yty = d.y.squaredNorm();
  return s;
}

double Criterion(const Sums& s, double t1, double t2, Eigen::VectorXd* beta, Eigen::MatrixXd* cov,
                 double* sigma2) {
  Eigen::VectorXd lambda(s.q);
  lambda.head(s.l1).setConstant(t1), lambda.tail(s.q - s.l1).setConstant(t2);
  // Lambda Z'Z Lambda + I, Lambda Z'X and Lambda Z'y.
  Eigen::MatrixXd a = lambda.asDiagonal() * s.ztz * lambda.asDiagonal();
  a.diagonal().array() += 1;
  const Eigen::MatrixXd zx = lambda.asDiagonal() * s.ztx;
  const Eigen::VectorXd zy = lambda.cwiseProduct(s.zty);
  const Eigen::LLT<Eigen::MatrixXd> lz(a);
  const Eigen::MatrixXd c = lz.matrixL().solve(zx);
  const Eigen::VectorXd cy = lz.matrixL().solve(zy);
  const Eigen::LLT<Eigen::MatrixXd> lx(s.xtx - c.transpose() * c);
  const Eigen::VectorXd b = lx.solve(s.xty - c.transpose() * cy);
  const Eigen::VectorXd u = lz.matrixU().solve(cy - c * b);
  // The penalised residual: y'y less the solution against the right-hand side.
  const double r2 = s.yty - u.dot(zy) - b.dot(s.xty);
  const double dof = static_cast<double>(s.n - s.p);
  const double ld = 2 * lz.matrixLLT().diagonal().array().log().sum() +
                    2 * lx.matrixLLT().diagonal().array().log().sum();
  if (beta) *beta = b;
  if (sigma2) *sigma2 = r2 / dof;
  if (cov) *cov = (r2 / dof) * lx.solve(Eigen::MatrixXd::Identity(s.p, s.p));
  return ld + dof * (1 + std::log(2 * std::numbers::pi * r2 / dof));
}

}  // namespace

double LmmRemlCriterion(const LmmData& d, double t1, double t2, Eigen::VectorXd* beta,
                        Eigen::MatrixXd* cov, double* sigma2) {
  return Criterion(SumsOf(d), t1, t2, beta, cov, sigma2);
}

LmmFit FitLmm(const LmmData& d) {
  assert(d.X.rows() == d.y.size() && d.levels1 >= 1 && d.levels2 >= 1);
  const Sums sums = SumsOf(d);
  auto f = [&](const Eigen::Vector2d& t) {
    return Criterion(sums, std::abs(t[0]), std::abs(t[1]), nullptr, nullptr, nullptr);
  };
  // Nelder-Mead on the two relative sds.
  std::array<Eigen::Vector2d, 3> x{Eigen::Vector2d(1, 1), Eigen::Vector2d(1.5, 1),
                                   Eigen::Vector2d(1, 1.5)};
  std::array<double, 3> fx{f(x[0]), f(x[1]), f(x[2])};
  LmmFit fit;
  for (int it = 0; it < 2000; ++it) {
    std::array<int, 3> o{0, 1, 2};
    std::sort(o.begin(), o.end(), [&](int a, int b) { return fx[a] < fx[b]; });
    const int best = o[0], mid = o[1], worst = o[2];
    if (fx[worst] - fx[best] < 1e-11 && (x[worst] - x[best]).norm() < 1e-9) {
      fit.converged = true;
      break;
    }
    const Eigen::Vector2d centre = (x[best] + x[mid]) / 2;
    const Eigen::Vector2d r = centre + (centre - x[worst]);
    const double fr = f(r);
    if (fr < fx[best]) {
      const Eigen::Vector2d e = centre + 2 * (centre - x[worst]);
      const double fe = f(e);
      if (fe < fr)
        x[worst] = e, fx[worst] = fe;
      else
        x[worst] = r, fx[worst] = fr;
    } else if (fr < fx[mid]) {
      x[worst] = r, fx[worst] = fr;
    } else {
      const Eigen::Vector2d c =
          fr < fx[worst] ? centre + 0.5 * (r - centre) : centre + 0.5 * (x[worst] - centre);
      const double fc = f(c);
      if (fc < std::min(fr, fx[worst])) {
        x[worst] = c, fx[worst] = fc;
      } else {  // shrink toward the best
        for (int k : {mid, worst}) x[k] = x[best] + 0.5 * (x[k] - x[best]), fx[k] = f(x[k]);
      }
    }
  }
  const int best = static_cast<int>(std::min_element(fx.begin(), fx.end()) - fx.begin());
  const double t1 = std::abs(x[best][0]), t2 = std::abs(x[best][1]);
  Eigen::MatrixXd cov;
  double sigma2 = 0;
  fit.reml_criterion = Criterion(sums, t1, t2, &fit.beta, &cov, &sigma2);
  fit.names = d.x_names;
  fit.se = cov.diagonal().cwiseSqrt();
  fit.t = fit.beta.cwiseQuotient(fit.se);
  fit.sd_residual = std::sqrt(sigma2);
  fit.sd1 = t1 * fit.sd_residual, fit.sd2 = t2 * fit.sd_residual;
  return fit;
}

}  // namespace facestudy::stats
