#pragma once
// Accuracy of the motion analysis on the built-in actors (or any folder of that layout):
// every complex expression is decomposed with techniques A and B on the common basis
// and compared with the ground truth, AU by AU.

#include <filesystem>
#include <string>
#include <vector>

#include "stimuli/solve/decompose.h"
#include "stimuli/solve/marker_basis.h"

namespace facestudy::solve {

struct EvaluationOptions {
  AlignmentOptions alignment;
  DecomposeOptions decompose;
  bool quiet = false;
};

struct ExpressionScore {
  std::string name;
  std::string technique;             // "A" or "B"
  int aus_scored = 0;                // AUs active in the ground truth
  double au_correlation_median = 0;  // median over those AUs of Pearson r (recovered, truth)
  double au_rmse_median = 0;         // median RMSE, on the scale of the single-AU peaks
  double residual_mm_rms = 0;        // RMS over frames of the per-frame marker residual
  // Jitter: the rms over frames and basis columns of the weights' second difference
  // (w[t+1] - 2 w[t] + w[t-1], per 120 Hz frame), recovered and in the ground truth (AUs
  // the truth lacks count as 0); ratio = recovered / truth.
  double jitter = 0, truth_jitter = 0, jitter_ratio = 0;
};

struct Evaluation {
  std::vector<std::string> basis;  // the common basis used
  std::vector<ExpressionScore> expressions;
  double noise_mm = 0;  // the data set's marker noise, sd per coordinate
  // Medians over the expressions, technique A.
  double median_correlation_a = 0, median_rmse_a = 0, median_residual_a = 0;
  double median_jitter_ratio_a = 0;
  std::vector<std::string> warnings;
  std::string Table() const;
};

// Evaluates on `dir` (scan/, mocap/basis/, mocap/takes/, ground_truth.json as written
// by `facestudy actors`). Throws InputError for a folder of another layout.
Evaluation EvaluateOnActors(const std::filesystem::path& dir, const EvaluationOptions& options);

}  // namespace facestudy::solve
