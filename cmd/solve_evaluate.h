#pragma once
// `facestudy solve --evaluate`: techniques A and B scored against the ground truth of a
// data set written by `facestudy actors` (stimuli/solve/evaluate.h), printed as a table or
// as JSON.

#include <string>

#include "stimuli/solve/evaluate.h"

namespace facestudy::cli {

// Evaluates on `actors` and prints the result (JSON with `json`: null for a score that is
// not finite); the data set's warnings go to stderr.
void RunSolveEvaluate(const std::string& actors, const solve::EvaluationOptions& options,
                      bool json);

}  // namespace facestudy::cli
