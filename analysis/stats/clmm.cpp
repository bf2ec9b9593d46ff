#include "analysis/stats/clmm.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <thread>

namespace facestudy::stats {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Logistic(double x) {
  return x >= 0 ? 1 / (1 + std::exp(-x)) : std::exp(x) / (1 + std::exp(x));
}

// log P(y | eta) and its first two derivatives in eta, for the category between the
// thresholds lo < hi (lo = -inf for the first, hi = +inf for the last).
struct Term {
  double l = 0, d1 = 0, d2 = 0;
};

Term RatingTerm(double lo, double hi, double eta) {
  const double a = hi - eta, c = lo - eta;
  const double fa = std::isinf(a) ? 1.0 : Logistic(a), fc = std::isinf(c) ? 0.0 : Logistic(c);
  // P = F(a) - F(c), on the tail where it does not cancel.
  const double p = c > 0 ? Logistic(-c) - (std::isinf(a) ? 0.0 : Logistic(-a)) : fa - fc;
  const double da = std::isinf(a) ? 0.0 : fa * (1 - fa), dc = std::isinf(c) ? 0.0 : fc * (1 - fc);
  const double d1 = da - dc, d2 = da * (1 - 2 * fa) - dc * (1 - 2 * fc);
  Term t;
  t.l = std::log(std::max(p, 1e-300));
  t.d1 = -d1 / p;
  t.d2 = d2 / p - (d1 / p) * (d1 / p);
  return t;
}

// The thresholds about category y (1-based) of `theta` (K - 1).
void Bounds(const Eigen::VectorXd& theta, int y, double& lo, double& hi) {
  lo = y == 1 ? -kInf : theta[y - 2];
  hi = y == static_cast<int>(theta.size()) + 1 ? kInf : theta[y - 1];
}

// h(b) and, with `neg_h` non-null, the gradient (into `grad`) and -H at b.
double Inner(const OrdinalData& d, const Eigen::VectorXd& theta, const Eigen::VectorXd& xb,
             double s1, double s2, const Eigen::VectorXd& b, Eigen::VectorXd* grad,
             Eigen::MatrixXd* neg_h) {
  const int l1 = d.levels1;
  double h = -0.5 * b.squaredNorm();
  if (grad) *grad = -b;
  if (neg_h) neg_h->setIdentity(b.size(), b.size());
  for (size_t n = 0; n < d.y.size(); ++n) {
    const int i = d.group1[n], j = l1 + d.group2[n];
    double lo, hi;
    Bounds(theta, d.y[n], lo, hi);
    const Term t = RatingTerm(lo, hi, xb[static_cast<Eigen::Index>(n)] + s1 * b[i] + s2 * b[j]);
    h += t.l;
    if (!grad) continue;
    (*grad)[i] += s1 * t.d1, (*grad)[j] += s2 * t.d1;
    (*neg_h)(i, i) -= s1 * s1 * t.d2, (*neg_h)(j, j) -= s2 * s2 * t.d2;
    (*neg_h)(i, j) -= s1 * s2 * t.d2, (*neg_h)(j, i) -= s1 * s2 * t.d2;
  }
  return h;
}

}  // namespace

double ClmmLaplace(const OrdinalData& d, const Eigen::VectorXd& theta, const Eigen::VectorXd& beta,
                   double s1, double s2, Eigen::VectorXd& b) {
  for (Eigen::Index k = 1; k < theta.size(); ++k)
    if (!(theta[k] > theta[k - 1])) return -kInf;
  const Eigen::VectorXd xb = d.X.cols() > 0
                                 ? Eigen::VectorXd(d.X * beta)
                                 : Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d.y.size()));
  const int q = d.levels1 + d.levels2;
  if (b.size() != q || !b.allFinite()) b = Eigen::VectorXd::Zero(q);
  const Eigen::VectorXd b0 = b;  // restored where the parameters have no finite likelihood
  Eigen::VectorXd grad;
  Eigen::MatrixXd neg_h;
  double h = Inner(d, theta, xb, s1, s2, b, &grad, &neg_h);
  // Newton's method, halving a step that lowers h; done when the full step is below 1e-10
  // (h is concave, so a step that rounding alone refuses is taken whole).
  Eigen::VectorXd grad_next;
  Eigen::MatrixXd neg_h_next;
  for (int it = 0; it < 100; ++it) {
    const Eigen::VectorXd step = neg_h.llt().solve(grad);
    if (!(step.lpNorm<Eigen::Infinity>() > 1e-10)) break;
    // The full step with its gradient and Hessian in one pass; halved only if it lowers h.
    Eigen::VectorXd next = b + step;
    double h_next = Inner(d, theta, xb, s1, s2, next, &grad_next, &neg_h_next);
    for (double t = 0.5; t > 1e-6 && !(h_next >= h - 1e-9); t /= 2) {
      next = b + t * step;
      h_next = Inner(d, theta, xb, s1, s2, next, &grad_next, &neg_h_next);
    }
    b.swap(next), grad.swap(grad_next), neg_h.swap(neg_h_next);
    h = h_next;
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(neg_h);
  const double f = h - llt.matrixLLT().diagonal().array().log().sum();
  if (llt.info() != Eigen::Success || !std::isfinite(f) || !b.allFinite()) {
    b = b0;
    return -kInf;
  }
  return f;
}

namespace {

// The optimiser's parameters z = (theta_1, log gaps, beta, s1, s2) and the model's.
struct Params {
  int k = 0, p = 0;  // thresholds, fixed effects
  Eigen::VectorXd Natural(const Eigen::VectorXd& z) const {
    Eigen::VectorXd w = z;
    for (int j = 1; j < k; ++j) w[j] = w[j - 1] + std::exp(z[j]);
    return w;
  }
  Eigen::VectorXd FromNatural(const Eigen::VectorXd& w) const {
    Eigen::VectorXd z = w;
    for (int j = 1; j < k; ++j) z[j] = std::log(std::max(w[j] - w[j - 1], 1e-8));
    return z;
  }
};

// F at natural parameters w = (theta, beta, s1, s2), warm-started from `b`.
double LaplaceAt(const OrdinalData& d, const Params& m, const Eigen::VectorXd& w,
                 Eigen::VectorXd& b, int& evaluations) {
  ++evaluations;
  return ClmmLaplace(d, w.head(m.k), w.segment(m.k, m.p), w[m.k + m.p], w[m.k + m.p + 1], b);
}

// Start: thresholds at the logits of the ratings' cumulative shares.
Eigen::VectorXd Start(const OrdinalData& d, const Params& m) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(m.k + m.p + 2);
  std::vector<double> count(static_cast<size_t>(d.categories) + 1, 0);
  for (int y : d.y) ++count[static_cast<size_t>(y)];
  double cum = 0;
  for (int j = 0; j < m.k; ++j) {
    cum += count[static_cast<size_t>(j) + 1];
    const double share = std::clamp(cum / static_cast<double>(d.y.size()), 0.02, 0.98);
    w[j] = std::log(share / (1 - share));
    if (j > 0) w[j] = std::max(w[j], w[j - 1] + 0.05);
  }
  w[m.k + m.p] = w[m.k + m.p + 1] = 0.5;
  return w;
}

// -F's gradient in z by central differences.
// Far from the optimum (`forward`, with -F at z `f`) forward differences, half the cost:
// their error, about 1e-5 of the curvature, is far below the gradient there.
Eigen::VectorXd Gradient(const OrdinalData& d, const Params& m, const Eigen::VectorXd& z,
                         Eigen::VectorXd& b, int& evaluations, bool forward = false, double f = 0) {
  Eigen::VectorXd g(z.size());
  // The coordinates shared by two threads, each with its own random-effects start.
  auto part = [&](Eigen::Index first, Eigen::VectorXd start, int* count) {
    for (Eigen::Index j = first; j < z.size(); j += 2) {
      const double h = 1e-5 * (1 + std::abs(z[j]));
      Eigen::VectorXd a = z, c = z;
      a[j] += h, c[j] -= h;
      const double fa = -LaplaceAt(d, m, m.Natural(a), start, *count);
      g[j] = forward ? (fa - f) / h : (fa + LaplaceAt(d, m, m.Natural(c), start, *count)) / (2 * h);
    }
  };
  int second = 0;
  std::thread other(part, 1, b, &second);
  part(0, b, &evaluations);
  other.join();
  evaluations += second;
  return g;
}

// F's Hessian in the natural parameters w by central differences, its rows shared by two
// threads (each with its own random-effects start; the evaluations are independent).
Eigen::MatrixXd Hessian(const OrdinalData& d, const Params& m, const Eigen::VectorXd& w,
                        Eigen::VectorXd& b, int& evaluations) {
  const Eigen::Index n = w.size();
  Eigen::MatrixXd hess(n, n);
  Eigen::VectorXd h(n);
  for (Eigen::Index j = 0; j < n; ++j) h[j] = 1e-4 * (1 + std::abs(w[j]));
  const double f0 = LaplaceAt(d, m, w, b, evaluations);
  auto rows = [&](Eigen::Index first, Eigen::VectorXd start, int* count) {
    auto at = [&](Eigen::Index i, double si, Eigen::Index j, double sj) {
      Eigen::VectorXd x = w;
      x[i] += si * h[i], x[j] += sj * h[j];
      return LaplaceAt(d, m, x, start, *count);
    };
    for (Eigen::Index i = first; i < n; i += 2) {
      hess(i, i) = (at(i, 1, i, 0) - 2 * f0 + at(i, -1, i, 0)) / (h[i] * h[i]);
      for (Eigen::Index j = 0; j < i; ++j)
        hess(i, j) = (at(i, 1, j, 1) - at(i, 1, j, -1) - at(i, -1, j, 1) + at(i, -1, j, -1)) /
                     (4 * h[i] * h[j]);
    }
  };
  int second = 0;
  std::thread other(rows, 1, b, &second);
  rows(0, b, &evaluations);
  other.join();
  evaluations += second;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < i; ++j) hess(j, i) = hess(i, j);
  return hess;
}

}  // namespace

ClmmFit FitClmm(const OrdinalData& d) {
  assert(d.categories >= 2 && d.levels1 >= 1 && d.levels2 >= 1);
  assert(d.group1.size() == d.y.size() && d.group2.size() == d.y.size());
  assert(d.X.rows() == static_cast<Eigen::Index>(d.y.size()) || d.X.cols() == 0);
  Params m{d.categories - 1, static_cast<int>(d.X.cols())};
  ClmmFit fit;
  Eigen::VectorXd b;
  Eigen::VectorXd z = m.FromNatural(Start(d, m));
  double f = -LaplaceAt(d, m, m.Natural(z), b, fit.evaluations);
  Eigen::VectorXd g = Gradient(d, m, z, b, fit.evaluations);
  // The first step as long as 0.1 of the gradient's scale; BFGS learns the rest.
  Eigen::MatrixXd inv =
      Eigen::MatrixXd::Identity(z.size(), z.size()) * (0.1 / std::max(1.0, g.norm()));
  for (int it = 0; it < 500; ++it) {
    if (g.lpNorm<Eigen::Infinity>() < 1e-6) {
      fit.converged = true;
      break;
    }
    Eigen::VectorXd dir = -inv * g;
    if (dir.dot(g) >= 0) {  // not a descent: start BFGS again
      inv.setIdentity();
      inv *= 0.1 / std::max(1.0, g.norm());
      dir = -inv * g;
    }
    double t = 1, f_next = kInf;
    Eigen::VectorXd z_next;
    for (int k = 0; k < 40; ++k, t /= 2) {
      z_next = z + t * dir;
      f_next = -LaplaceAt(d, m, m.Natural(z_next), b, fit.evaluations);
      if (f_next <= f + 1e-4 * t * dir.dot(g)) break;
    }
    if (!(f_next < f)) {  // no progress along the direction
      fit.converged = g.lpNorm<Eigen::Infinity>() < 1e-4;
      break;
    }
    const bool far = g.lpNorm<Eigen::Infinity>() > 1e-1;
    Eigen::VectorXd g_next = Gradient(d, m, z_next, b, fit.evaluations, far, f_next);
    if (far && g_next.lpNorm<Eigen::Infinity>() <= 1e-1)  // near now: the accurate one
      g_next = Gradient(d, m, z_next, b, fit.evaluations);
    const Eigen::VectorXd s = z_next - z, y = g_next - g;
    const double sy = s.dot(y);
    if (sy > 1e-12) {  // the BFGS update of the inverse Hessian
      const Eigen::MatrixXd i_n = Eigen::MatrixXd::Identity(z.size(), z.size());
      inv = (i_n - s * y.transpose() / sy) * inv * (i_n - y * s.transpose() / sy) +
            s * s.transpose() / sy;
    }
    z = z_next, f = f_next, g = g_next;
  }
  const Eigen::VectorXd w = m.Natural(z);
  fit.log_likelihood = -f;
  fit.thresholds = w.head(m.k);
  fit.beta = w.segment(m.k, m.p);
  fit.sd1 = std::abs(w[m.k + m.p]), fit.sd2 = std::abs(w[m.k + m.p + 1]);
  fit.names = d.x_names;
  // Standard errors: the inverse of -F's Hessian over all parameters, else over the
  // thresholds' and beta's block (a sd at 0, where F is flat in it).
  const Eigen::MatrixXd hess = -Hessian(d, m, w, b, fit.evaluations);
  Eigen::LDLT<Eigen::MatrixXd> full(hess);
  Eigen::MatrixXd cov;
  if (full.info() == Eigen::Success && full.isPositive() &&
      full.vectorD().minCoeff() > 1e-8 * full.vectorD().maxCoeff())
    cov = full.solve(Eigen::MatrixXd::Identity(hess.rows(), hess.cols()));
  else
    cov = hess.topLeftCorner(m.k + m.p, m.k + m.p)
              .ldlt()
              .solve(Eigen::MatrixXd::Identity(m.k + m.p, m.k + m.p));
  const Eigen::VectorXd se = cov.diagonal().head(m.k + m.p).cwiseMax(0).cwiseSqrt();
  fit.threshold_se = se.head(m.k);
  fit.se = se.segment(m.k, m.p);
  fit.z = fit.beta.cwiseQuotient(fit.se);
  fit.p.resize(m.p);
  for (int j = 0; j < m.p; ++j) fit.p[j] = std::erfc(std::abs(fit.z[j]) / std::sqrt(2.0));
  return fit;
}

}  // namespace facestudy::stats
