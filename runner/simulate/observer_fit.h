#pragma once
// The observer model fitted to the paper by simulated moments: the parameters that move
// the paper's statistics (intercept, the slopes of head speed, duration, mesh difference
// and animated-movies experience, the participants' spread, the questionnaire's gender
// gaps) are chosen so that the mean of each statistic over simulated studies of the
// paper's design comes closest to the paper's value, each in units of its sampling
// spread:
//   loss = sum_k ((mean_s g_k(stat_k,s) - g_k(paper_k)) / scale_k)^2
// with g the identity for the count of significant expressions (scale 1.5), log for the
// F ratio (scale 0.35), and Fisher's atanh for each correlation (scale 1 / sqrt(n - 3),
// n the expressions or the participants it runs over). The studies use common random
// numbers (seeds first_seed ... first_seed + studies - 1), so the loss is a deterministic
// function of the parameters; Nelder-Mead minimises it. The lapse, side bias and reaction
// times keep their values (the paper reports nothing that fixes them).

#include <functional>
#include <string>
#include <vector>

#include "runner/simulate/paper_moments.h"

namespace facestudy::simulate {

struct ObserverFitOptions {
  int studies = 200;       // simulated studies per evaluation of the loss
  int evaluations = 1500;  // at most
  uint64_t first_seed = 1;
};

struct ObserverFit {
  ObserverModel model;
  double loss_start = 0, loss = 0;
  int evaluations = 0;
};

// The names of the fitted parameters, in the order the fit varies them.
const std::vector<std::string>& FittedObserverParameters();

// The loss above of `model` (dimensionless, >= 0).
double MomentLoss(const PaperStudySimulator& simulator, const ObserverModel& model, int studies,
                  uint64_t first_seed = 1);

// Fits from `start`; `progress(evaluations, best loss)` is called every 50 evaluations.
ObserverFit FitObserverToPaper(const PaperStudySimulator& simulator, const ObserverModel& start,
                               const ObserverFitOptions& options,
                               const std::function<void(int, double)>& progress = {});

}  // namespace facestudy::simulate
