#pragma once
// Non-negative (and optionally upper-bounded) least squares by an active-set method
// (Lawson & Hanson 1974, ch. 23) on the Gram form: minimise 1/2 w'Gw - c'w subject to
// 0 <= w <= upper, with G = B'B (k x k, symmetric positive semi-definite) and c = B'd,
// which is ||Bw - d||^2 / 2 up to a constant. Working on G and c makes a frame cost
// O(k^2) after the O(mk) product B'd, and the previous frame's free set is a warm start.
// Eigen 3.4 has no NNLS.

#include <Eigen/Core>
#include <limits>
#include <vector>

namespace facestudy::solve {

struct BoundedLsOptions {
  double upper = std::numeric_limits<double>::infinity();  // per-weight upper bound
  int max_iterations = 200;                                // active-set changes before giving up
  double tolerance = 1e-10;  // on the gradient, relative to max|c| (KKT test)
};

struct BoundedLsSummary {
  int iterations = 0;      // active-set changes
  bool converged = false;  // the KKT conditions hold within tolerance
};

// The solver with its workspace: SetGram() once per Gram matrix (the precompute step),
// then Solve() per right-hand side. When consecutive solves end on the same free set,
// the Cholesky factor of G_FF is reused, so a warm-started frame costs O(k^2).
class BoundedLsSolver {
 public:
  explicit BoundedLsSolver(const BoundedLsOptions& options = {}) : options_(options) {}
  // G: k x k, SPD on every free set that arises. Invalidates the factor.
  void SetGram(const Eigen::MatrixXd& G);
  // As SolveBoundedLs for the Gram matrix of the last SetGram().
  BoundedLsSummary Solve(const Eigen::VectorXd& c, Eigen::VectorXd& w);

 private:
  // The Cholesky factor L of G over the free set, kept in the order entries were freed:
  // freeing an entry appends a row (O(n^2)); fixing one recomputes the rows after it.
  void SyncFactor();
  void Append(int j);
  void Refactor(int from_row);
  void SolveFree(const Eigen::VectorXd& c, const Eigen::VectorXd& w);
  bool StepToFeasible(const Eigen::VectorXd& c, Eigen::VectorXd& w, BoundedLsSummary& sum);
  BoundedLsOptions options_;
  Eigen::MatrixXd G_;
  std::vector<unsigned char> state_;  // 0 at lower bound, 1 free, 2 at upper bound
  std::vector<int> order_;            // free entries, factor row order
  std::vector<unsigned char> in_order_;
  std::vector<int> nz_;
  Eigen::MatrixXd L_;  // lower triangle, rows/cols in order_
  Eigen::VectorXd rhs_, z_, g_, y_;
};

// Solves in place: on entry `w` (k) is a feasible warm start (0 <= w <= upper; use zeros
// for a cold start) whose free entries (strictly between the bounds) seed the free set;
// on exit it is the minimiser. G must be k x k SPD on every free set that arises
// (true when B has full column rank).
BoundedLsSummary SolveBoundedLs(const Eigen::MatrixXd& G, const Eigen::VectorXd& c,
                                Eigen::VectorXd& w, const BoundedLsOptions& options = {});

// The largest violation of the KKT conditions of the bounded problem at `w`, in units of
// the gradient: 0 for an exact minimiser. Stationary on free entries, gradient pointing
// out of the box on bound entries, and feasibility.
double KktViolation(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, const Eigen::VectorXd& w,
                    double upper = std::numeric_limits<double>::infinity());

// The textbook Lawson-Hanson NNLS on the full matrix (m x k B, m d), cold start, each
// inner solve a QR of the free columns of B: the reference the benchmark compares with.
Eigen::VectorXd TextbookNnls(const Eigen::MatrixXd& B, const Eigen::VectorXd& d,
                             int max_iterations = 500);

}  // namespace facestudy::solve
