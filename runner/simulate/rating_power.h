#pragma once
// The power of a rating design (acr, dcr, mushra): whole studies of simulated raters
// (rater.h, the observer model's `rater`), in memory, each participant rating every item x
// rated condition (a MUSHRA trial: every hidden clip) once a block of the protocol, every
// question; each study's ratings fitted as `analyze --ratings` fits them
// (study::FitRatingModels: the cumulative link mixed model of ratings on whole points,
// else the linear mixed model, both with random intercepts for participant and item), and
// a condition's difference to the model's base (the design's reference where it is rated,
// MUSHRA's hidden reference; else the first rated condition) significant when its
// two-tailed Wald p is below alpha (the linear model's t read as normal: lmer gives no
// degrees of freedom). Observer screening is not simulated: every rater is attentive.

#include <string>
#include <vector>

#include "runner/protocol/protocol.h"
#include "runner/simulate/power.h"

namespace facestudy::simulate {

struct RatingPowerPoint {
  int participants = 0;
  std::vector<double> power;  // per question x condition but the base, question by question
  double all_power = 0;       // every condition of every question significant in one study
};

struct RatingPower {
  std::vector<std::string> questions;    // Q, the design's
  std::vector<std::string> conditions;   // C, the base first
  std::vector<RatingPowerPoint> points;  // one per sample size, in options' order
};

// The power of `protocol`'s rating design (pairs resolved) at options.participants, with
// options.simulations studies each from options.seed, the raters of options.model.rater;
// progress by study (facestudy/common/progress.h). Throws InputError as CheckQualities does.
RatingPower EstimateRatingPower(const protocol::Protocol& protocol, const PowerOptions& options);

}  // namespace facestudy::simulate
