#include "stimuli/solve/decompose.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "stimuli/solve/bounded_least_squares.h"

namespace facestudy::solve {

bool DecomposeOptions::IsValid(std::string* error) const {
  if (!(smooth_lambda >= 0) || !std::isfinite(smooth_lambda)) {
    *error = "smooth_lambda must be a finite number >= 0 (mm^2)";
    return false;
  }
  return true;
}

std::string Decomposition::BriefReport() const {
  std::vector<double> r(residual_mm.data(), residual_mm.data() + residual_mm.size());
  std::sort(r.begin(), r.end());
  const double median = r.empty() ? 0 : r[r.size() / 2];
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "%ld frames x %zu weights, residual median %.3f mm (max %.3f), solve %.2f ms, KKT %.1e%s",
      static_cast<long>(weights.cols()), labels.size(), median, r.empty() ? 0 : r.back(),
      solve_seconds * 1e3, max_kkt_violation,
      unconverged_frames
          ? (", " + std::to_string(unconverged_frames) + " frames unconverged").c_str()
          : "");
  return buf;
}

Decomposition Decompose(const Eigen::MatrixXd& B, const std::vector<std::string>& labels,
                        const AlignedTake& take, const DecomposeOptions& options) {
  const int k = static_cast<int>(B.cols());
  const int frames = take.frames();
  Decomposition out;
  out.labels = labels;
  out.weights.setZero(k, frames);
  out.residual_mm.setZero(frames);
  BoundedLsOptions bo;
  if (options.upper_bound) bo.upper = 1.0;
  const double lambda = options.smooth_lambda;

  // Complete frames share one Gram matrix (the precompute); a frame with missing
  // markers gets the Gram matrix of the rows present.
  const Eigen::MatrixXd gram = B.transpose() * B;
  Eigen::MatrixXd G = gram;
  G.diagonal().array() += lambda;
  BoundedLsSolver complete_solver(bo), partial_solver(bo);
  complete_solver.SetGram(G);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(k), prev = w, c(k), c0(k), d(B.rows());
  Eigen::MatrixXd Bv, Gv;
  const auto start = std::chrono::steady_clock::now();
  for (int f = 0; f < frames; ++f) {
    d = take.aligned.col(f) - take.neutral;
    const bool complete = !d.hasNaN();
    const Eigen::MatrixXd* Gp = &G;
    const Eigen::MatrixXd* G0 = &gram;
    BoundedLsSolver* solver = &complete_solver;
    int present = take.markers();
    if (complete) {
      c0.noalias() = B.transpose() * d;
    } else {
      Bv = B;
      for (int m = 0; m < take.markers(); ++m)
        if (std::isnan(d[3 * m]))
          Bv.middleRows<3>(3 * m).setZero(), d.segment<3>(3 * m).setZero(), --present;
      Gv = Bv.transpose() * Bv;
      c0.noalias() = Bv.transpose() * d;
      G0 = &Gv;
      Gv.diagonal().array() += lambda;
      partial_solver.SetGram(Gv);
      Gv.diagonal().array() -= lambda;
      solver = &partial_solver;
      Gp = nullptr;
    }
    c = c0;
    if (lambda > 0) c += lambda * prev;
    const BoundedLsSummary s = solver->Solve(c, w);  // w: warm start from frame f-1
    if (!s.converged) ++out.unconverged_frames;
    if (Gp) {
      out.max_kkt_violation =
          std::max(out.max_kkt_violation,
                   KktViolation(*Gp, c, w, bo.upper) / std::max(1.0, c.cwiseAbs().maxCoeff()));
    } else {
      Eigen::MatrixXd Gs = Gv;
      Gs.diagonal().array() += lambda;
      out.max_kkt_violation =
          std::max(out.max_kkt_violation,
                   KktViolation(Gs, c, w, bo.upper) / std::max(1.0, c.cwiseAbs().maxCoeff()));
    }
    out.weights.col(f) = w;
    prev = w;
    // |Bw - d|^2 = w'G0w - 2w'c0 + d'd over the markers present, without a second pass
    // over B.
    const double sq = std::max(0.0, w.dot(*G0 * w) - 2 * w.dot(c0) + d.squaredNorm());
    out.residual_mm[f] = present ? std::sqrt(sq / present) : 0.0;
  }
  out.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace facestudy::solve
