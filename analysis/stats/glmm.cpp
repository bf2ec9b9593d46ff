#include "analysis/stats/glmm.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <functional>

namespace facestudy::stats {

namespace {

// The Laplace log-likelihood at (beta, log s1, log s2); `b` carries the random effects
// between calls as a warm start for the inner Newton iteration.
double LaplaceLogLik(const GlmmData& d, const Eigen::VectorXd& beta, double log_s1, double log_s2,
                     Eigen::VectorXd& b) {
  const int q1 = d.levels1, q = d.levels1 + d.levels2;
  const size_t n = d.y.size();
  const double s1 = std::exp(log_s1), s2 = std::exp(log_s2);
  Eigen::VectorXd dinv(q);
  dinv.head(q1).setConstant(1 / (s1 * s1));
  dinv.tail(q - q1).setConstant(1 / (s2 * s2));
  const Eigen::VectorXd fixed = d.X * beta;
  Eigen::MatrixXd H(q, q);
  Eigen::VectorXd g(q);
  double loglik = 0;
  for (int it = 0; it < 50; ++it) {
    H.setZero();
    g = -dinv.cwiseProduct(b);
    loglik = 0;
    for (size_t i = 0; i < n; ++i) {
      const int a = d.group1[i], e = q1 + d.group2[i];
      const double eta = fixed[static_cast<Eigen::Index>(i)] + b[a] + b[e];
      const double mu = 1 / (1 + std::exp(-eta));
      const double w = std::max(mu * (1 - mu), 1e-12);
      g[a] += d.y[i] - mu, g[e] += d.y[i] - mu;
      H(a, a) += w, H(e, e) += w, H(a, e) += w, H(e, a) += w;
      loglik += d.y[i] ? -std::log1p(std::exp(-eta)) : -std::log1p(std::exp(eta));
    }
    H.diagonal() += dinv;
    const Eigen::VectorXd step = H.ldlt().solve(g);
    b += step;
    if (step.cwiseAbs().maxCoeff() < 1e-10) break;
  }
  // Recompute at the final b: log p(y|b) - b'D^-1 b / 2 - log det(I + D^1/2 Z'WZ D^1/2) / 2.
  H.setZero();
  loglik = 0;
  for (size_t i = 0; i < n; ++i) {
    const int a = d.group1[i], e = q1 + d.group2[i];
    const double eta = fixed[static_cast<Eigen::Index>(i)] + b[a] + b[e];
    const double mu = 1 / (1 + std::exp(-eta));
    const double w = mu * (1 - mu);
    H(a, a) += w, H(e, e) += w, H(a, e) += w, H(e, a) += w;
    loglik += d.y[i] ? -std::log1p(std::exp(-eta)) : -std::log1p(std::exp(eta));
  }
  Eigen::VectorXd dsq(q);
  dsq.head(q1).setConstant(s1);
  dsq.tail(q - q1).setConstant(s2);
  Eigen::MatrixXd M = dsq.asDiagonal() * H * dsq.asDiagonal();
  M.diagonal().array() += 1.0;
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  double logdet = 0;
  for (int i = 0; i < q; ++i) logdet += 2 * std::log(llt.matrixL()(i, i));
  return loglik - 0.5 * b.dot(dinv.cwiseProduct(b)) - 0.5 * logdet;
}

// Nelder-Mead minimisation of f over R^m from x0 with initial step `step`.
Eigen::VectorXd NelderMead(const std::function<double(const Eigen::VectorXd&)>& f,
                           Eigen::VectorXd x0, double step, int max_eval, int* evaluations,
                           bool* converged) {
  const int m = static_cast<int>(x0.size());
  std::vector<Eigen::VectorXd> s(m + 1, x0);
  std::vector<double> fs(m + 1);
  for (int i = 0; i < m; ++i) s[i + 1][i] += step;
  for (int i = 0; i <= m; ++i) fs[i] = f(s[i]);
  int evals = m + 1;
  *converged = false;
  while (evals < max_eval) {
    std::vector<int> o(m + 1);
    for (int i = 0; i <= m; ++i) o[i] = i;
    std::sort(o.begin(), o.end(), [&](int a, int b) { return fs[a] < fs[b]; });
    const int best = o[0], worst = o[m], second = o[m - 1];
    if (std::abs(fs[worst] - fs[best]) < 1e-9 * (1 + std::abs(fs[best]))) {
      *converged = true;
      break;
    }
    Eigen::VectorXd centroid = Eigen::VectorXd::Zero(m);
    for (int i = 0; i < m; ++i) centroid += s[o[i]] / m;
    const Eigen::VectorXd xr = centroid + (centroid - s[worst]);
    const double fr = f(xr);
    ++evals;
    if (fr < fs[best]) {
      const Eigen::VectorXd xe = centroid + 2 * (centroid - s[worst]);
      const double fe = f(xe);
      ++evals;
      if (fe < fr)
        s[worst] = xe, fs[worst] = fe;
      else
        s[worst] = xr, fs[worst] = fr;
    } else if (fr < fs[second]) {
      s[worst] = xr, fs[worst] = fr;
    } else {
      const Eigen::VectorXd xc = centroid + 0.5 * (s[worst] - centroid);
      const double fc = f(xc);
      ++evals;
      if (fc < fs[worst]) {
        s[worst] = xc, fs[worst] = fc;
      } else {
        for (int i = 1; i <= m; ++i) {
          s[o[i]] = s[best] + 0.5 * (s[o[i]] - s[best]);
          fs[o[i]] = f(s[o[i]]);
          ++evals;
        }
      }
    }
  }
  *evaluations = evals;
  return s[static_cast<size_t>(std::min_element(fs.begin(), fs.end()) - fs.begin())];
}

}  // namespace

GlmmFit FitLogisticGlmm(const GlmmData& d) {
  const int p = static_cast<int>(d.X.cols());
  const int q = d.levels1 + d.levels2;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(q);
  // Parameters: beta (p), log s1, log s2 (bounded to [-7, 3] to keep the optimum finite
  // when a variance is estimated at zero).
  auto unpack = [&](const Eigen::VectorXd& x, Eigen::VectorXd& beta, double& l1, double& l2) {
    beta = x.head(p);
    l1 = std::clamp(x[p], -7.0, 3.0);
    l2 = std::clamp(x[p + 1], -7.0, 3.0);
  };
  auto negll = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd beta;
    double l1, l2;
    unpack(x, beta, l1, l2);
    return -LaplaceLogLik(d, beta, l1, l2, b);
  };
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(p + 2);
  x0[p] = std::log(0.5), x0[p + 1] = std::log(0.5);
  GlmmFit fit;
  bool conv1 = false, conv2 = false;
  int e1 = 0, e2 = 0;
  Eigen::VectorXd x = NelderMead(negll, x0, 0.5, 2000, &e1, &conv1);
  x = NelderMead(negll, x, 0.1, 2000, &e2, &conv2);  // restart: Nelder-Mead can stall
  fit.evaluations = e1 + e2;
  fit.converged = conv2;
  fit.log_likelihood = -negll(x);
  // Standard errors from the numerical Hessian of the Laplace log-likelihood.
  const int m = p + 2;
  Eigen::MatrixXd Hm(m, m);
  const double h = 1e-3;
  for (int i = 0; i < m; ++i)
    for (int j = i; j < m; ++j) {
      auto at = [&](double di, double dj) {
        Eigen::VectorXd y = x;
        y[i] += di, y[j] += dj;
        return negll(y);
      };
      Hm(i, j) = Hm(j, i) = (at(h, h) - at(h, -h) - at(-h, h) + at(-h, -h)) / (4 * h * h);
    }
  // When a variance sits at its bound the full Hessian is singular; the fixed effects'
  // block alone (conditional on the variances) is used then.
  Eigen::MatrixXd cov;
  const Eigen::LLT<Eigen::MatrixXd> full(Hm);
  if (full.info() == Eigen::Success) {
    cov = full.solve(Eigen::MatrixXd::Identity(m, m));
  } else {
    cov = Eigen::MatrixXd::Zero(m, m);
    cov.topLeftCorner(p, p) = Hm.topLeftCorner(p, p).ldlt().solve(Eigen::MatrixXd::Identity(p, p));
  }
  fit.names = d.x_names;
  fit.beta = x.head(p);
  fit.se.resize(p), fit.z.resize(p), fit.p.resize(p);
  const boost::math::normal normal;
  for (int i = 0; i < p; ++i) {
    fit.se[i] = std::sqrt(std::max(cov(i, i), 0.0));
    fit.z[i] = fit.se[i] > 0 ? fit.beta[i] / fit.se[i] : 0;
    fit.p[i] = 2 * boost::math::cdf(boost::math::complement(normal, std::abs(fit.z[i])));
  }
  fit.sd1 = std::exp(std::clamp(x[p], -7.0, 3.0));
  fit.sd2 = std::exp(std::clamp(x[p + 1], -7.0, 3.0));
  if (fit.sd1 < 1e-2) fit.sd1 = 0;
  if (fit.sd2 < 1e-2) fit.sd2 = 0;
  return fit;
}

}  // namespace facestudy::stats
