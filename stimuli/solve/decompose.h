#pragma once
// Per-frame decomposition of a take into basis weights (the paper's section 2.3):
// minimise ||B w - d||^2 subject to w >= 0 (optionally w <= 1), with d the aligned frame
// minus the take's aligned neutral start, optionally plus lambda ||w_t - w_(t-1)||^2.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "stimuli/solve/take_alignment.h"

namespace facestudy::solve {

struct DecomposeOptions {
  bool upper_bound = false;  // w <= 1
  double smooth_lambda = 0;  // mm^2 per unit weight^2; 0 is the paper's method
  bool IsValid(std::string* error) const;
};

struct Decomposition {
  std::vector<std::string> labels;  // one per basis element
  Eigen::MatrixXd weights;          // K x frames
  Eigen::VectorXd residual_mm;      // per frame: RMS over markers of |B w - d| (mm)
  double max_kkt_violation = 0;     // over all frames (see KktViolation)
  int unconverged_frames = 0;
  double solve_seconds = 0;  // wall time of the solves
  std::string BriefReport() const;
};

// Decomposes every frame of `take` on the 3M x K basis `B` (rows in the take's marker
// order). Frames with missing markers use the rows of the markers present.
Decomposition Decompose(const Eigen::MatrixXd& B, const std::vector<std::string>& labels,
                        const AlignedTake& take, const DecomposeOptions& options);

}  // namespace facestudy::solve
