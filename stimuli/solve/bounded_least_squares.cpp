#include "stimuli/solve/bounded_least_squares.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace facestudy::solve {

namespace {
constexpr unsigned char kLower = 0, kFree = 1, kUpper = 2;
}

void BoundedLsSolver::SetGram(const Eigen::MatrixXd& G) {
  G_ = G;
  const Eigen::Index k = G.rows();
  state_.assign(static_cast<size_t>(k), kLower);
  order_.clear();
  order_.reserve(static_cast<size_t>(k));
  L_.setZero(k, k);
  rhs_.resize(k), z_.resize(k), g_.resize(k), y_.resize(k);
}

// Freeing an entry appends one row to the factor: O(n^2).
void BoundedLsSolver::Append(int j) {
  order_.push_back(j);
  Refactor(static_cast<int>(order_.size()) - 1);
}

// Recomputes the factor's rows from `from_row` on; earlier rows do not depend on them.
// A (numerically) dependent column keeps a tiny pivot: the step logic and the KKT test
// catch what this costs in accuracy.
void BoundedLsSolver::Refactor(int from_row) {
  const int n = static_cast<int>(order_.size());
  for (int r = from_row; r < n; ++r) {
    const int j = order_[r];
    double diag = G_(j, j);
    for (int c = 0; c < r; ++c) {
      double v = G_(j, order_[c]);
      for (int t = 0; t < c; ++t) v -= L_(r, t) * L_(c, t);
      v /= L_(c, c);
      L_(r, c) = v;
      diag -= v * v;
    }
    L_(r, r) = std::sqrt(std::max(diag, 1e-14 * std::max(1.0, G_(j, j))));
  }
}

// Brings the factor to the current free set: drops entries no longer free (refactoring
// the rows after the first one dropped) and appends the newly freed ones.
void BoundedLsSolver::SyncFactor() {
  int first_changed = static_cast<int>(order_.size());
  size_t keep = 0;
  for (size_t r = 0; r < order_.size(); ++r) {
    if (state_[order_[r]] == kFree) {
      order_[keep++] = order_[r];
    } else if (static_cast<int>(r) < first_changed) {
      first_changed = static_cast<int>(r);
    }
  }
  if (keep < order_.size()) {
    order_.resize(keep);
    Refactor(first_changed);
  }
  in_order_.assign(state_.size(), 0);
  for (int j : order_) in_order_[j] = 1;
  for (int i = 0; i < static_cast<int>(state_.size()); ++i)
    if (state_[i] == kFree && !in_order_[i]) Append(i);
}

// z = minimiser on the free set (G_FF z_F = c_F - G_FU * ub), equal to w elsewhere.
void BoundedLsSolver::SolveFree(const Eigen::VectorXd& c, const Eigen::VectorXd& w) {
  SyncFactor();
  const int k = static_cast<int>(c.size());
  const double ub = options_.upper;
  bool any_upper = false;
  for (int i = 0; i < k; ++i) any_upper |= state_[i] == kUpper;
  z_ = w;
  const int n = static_cast<int>(order_.size());
  for (int a = 0; a < n; ++a) {
    double r = c[order_[a]];
    if (any_upper)
      for (int j = 0; j < k; ++j)
        if (state_[j] == kUpper) r -= G_(order_[a], j) * ub;
    rhs_[a] = r;
  }
  // L y = rhs, then L' x = y.
  for (int a = 0; a < n; ++a) {
    double v = rhs_[a];
    for (int t = 0; t < a; ++t) v -= L_(a, t) * y_[t];
    y_[a] = v / L_(a, a);
  }
  for (int a = n - 1; a >= 0; --a) {
    double v = y_[a];
    for (int t = a + 1; t < n; ++t) v -= L_(t, a) * y_[t];
    y_[a] = v / L_(a, a);
  }
  for (int a = 0; a < n; ++a) z_[order_[a]] = y_[a];
}

// The inner loop: moves towards the minimiser on the free set, stopping at the first
// bound hit, until the free-set minimiser is feasible (true), or the iteration limit
// (false).
bool BoundedLsSolver::StepToFeasible(const Eigen::VectorXd& c, Eigen::VectorXd& w,
                                     BoundedLsSummary& sum) {
  const bool bounded = std::isfinite(options_.upper);
  const double ub = options_.upper;
  while (true) {
    SolveFree(c, w);
    double alpha = 1.0;
    int hit = -1;
    for (int i : order_) {
      if (z_[i] <= 0 && w[i] - z_[i] > 0) {
        const double a = w[i] / (w[i] - z_[i]);
        if (a < alpha) alpha = a, hit = i;
      } else if (bounded && z_[i] >= ub && z_[i] - w[i] > 0) {
        const double a = (ub - w[i]) / (z_[i] - w[i]);
        if (a < alpha) alpha = a, hit = i;
      }
    }
    if (hit < 0) {
      w = z_;
      return true;
    }
    w += alpha * (z_ - w);
    ++sum.iterations;
    for (int i : order_) {
      // The entry that stopped the step sits on the bound it hit; others may have
      // reached a bound within rounding.
      const bool to_lower = i == hit ? z_[i] <= 0 : w[i] <= 1e-14;
      const bool to_upper = bounded && (i == hit ? z_[i] > 0 : w[i] >= ub - 1e-14);
      if (to_lower)
        w[i] = 0, state_[i] = kLower;
      else if (to_upper)
        w[i] = ub, state_[i] = kUpper;
    }
    if (sum.iterations >= options_.max_iterations) return false;
  }
}

BoundedLsSummary BoundedLsSolver::Solve(const Eigen::VectorXd& c, Eigen::VectorXd& w) {
  const int k = static_cast<int>(c.size());
  const double ub = options_.upper;
  const bool bounded = std::isfinite(ub);
  const double tol = options_.tolerance * std::max(1.0, c.cwiseAbs().maxCoeff());
  BoundedLsSummary sum;
  for (int i = 0; i < k; ++i) {
    w[i] = std::clamp(w[i], 0.0, ub);
    state_[i] = w[i] <= 0 ? kLower : (bounded && w[i] >= ub) ? kUpper : kFree;
  }
  bool first_pass = true;
  while (sum.iterations < options_.max_iterations) {
    if (!StepToFeasible(c, w, sum)) return sum;
    // Outer loop: release the bound entry whose gradient most wants into the box. On
    // the first pass of a warm start every such entry is released at once: from one
    // frame to the next a few weights usually leave zero together.
    // Negative gradient c - G w, needed only on bound entries; w is zero off the free
    // and upper sets, so only those columns of G enter.
    nz_.clear();
    for (int j = 0; j < k; ++j)
      if (state_[j] != kLower) nz_.push_back(j);
    for (int i = 0; i < k; ++i) {
      if (state_[i] == kFree) continue;
      double v = c[i];
      for (int j : nz_) v -= G_(i, j) * w[j];
      g_[i] = v;
    }
    int best = -1, violators = 0;
    double best_v = tol;
    for (int i = 0; i < k; ++i) {
      const double v = state_[i] == kLower ? g_[i] : state_[i] == kUpper ? -g_[i] : 0.0;
      if (v > tol) ++violators;
      if (v > best_v) best_v = v, best = i;
    }
    if (best < 0) {
      sum.converged = true;
      return sum;
    }
    if (first_pass && violators > 1) {
      for (int i = 0; i < k; ++i) {
        const double v = state_[i] == kLower ? g_[i] : state_[i] == kUpper ? -g_[i] : 0.0;
        if (v > tol) state_[i] = kFree;
      }
    } else {
      state_[best] = kFree;
    }
    first_pass = false;
    ++sum.iterations;
  }
  return sum;
}

BoundedLsSummary SolveBoundedLs(const Eigen::MatrixXd& G, const Eigen::VectorXd& c,
                                Eigen::VectorXd& w, const BoundedLsOptions& options) {
  BoundedLsSolver solver(options);
  solver.SetGram(G);
  return solver.Solve(c, w);
}

double KktViolation(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, const Eigen::VectorXd& w,
                    double upper) {
  const Eigen::VectorXd g = c - G * w;
  double v = 0.0;
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    v = std::max(v, -w[i]);
    if (std::isfinite(upper)) v = std::max(v, w[i] - upper);
    const bool at_lower = w[i] <= 1e-12, at_upper = std::isfinite(upper) && w[i] >= upper - 1e-12;
    if (at_lower)
      v = std::max(v, g[i]);  // may not want to grow
    else if (at_upper)
      v = std::max(v, -g[i]);  // may not want to shrink
    else
      v = std::max(v, std::abs(g[i]));  // stationary
  }
  return v;
}

Eigen::VectorXd TextbookNnls(const Eigen::MatrixXd& B, const Eigen::VectorXd& d,
                             int max_iterations) {
  const int k = static_cast<int>(B.cols());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(k);
  std::vector<bool> passive(k, false);
  const double tol = 1e-10 * std::max(1.0, (B.transpose() * d).cwiseAbs().maxCoeff());
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd wgrad = B.transpose() * (d - B * x);
    int j = -1;
    double best = tol;
    for (int i = 0; i < k; ++i)
      if (!passive[i] && wgrad[i] > best) best = wgrad[i], j = i;
    if (j < 0) break;
    passive[j] = true;
    while (true) {
      std::vector<int> p;
      for (int i = 0; i < k; ++i)
        if (passive[i]) p.push_back(i);
      Eigen::MatrixXd Bp(B.rows(), static_cast<Eigen::Index>(p.size()));
      for (size_t a = 0; a < p.size(); ++a) Bp.col(static_cast<Eigen::Index>(a)) = B.col(p[a]);
      const Eigen::VectorXd zp = Bp.colPivHouseholderQr().solve(d);
      Eigen::VectorXd z = Eigen::VectorXd::Zero(k);
      for (size_t a = 0; a < p.size(); ++a) z[p[a]] = zp[static_cast<Eigen::Index>(a)];
      bool feasible = true;
      for (int i : p) feasible &= z[i] > 0;
      if (feasible) {
        x = z;
        break;
      }
      double alpha = 1.0;
      for (int i : p)
        if (z[i] <= 0) alpha = std::min(alpha, x[i] / (x[i] - z[i]));
      x += alpha * (z - x);
      for (int i : p)
        if (x[i] <= 1e-14) passive[i] = false, x[i] = 0;
    }
  }
  return x;
}

}  // namespace facestudy::solve
