#pragma once
// The observer model fitted to a pilot's trials, for `facestudy power --pilot` to write as
// an observer TOML (observer_file.h) that a user can edit and pass back with --observer:
//   - the worths of the design's conditions (its first condition fixed at 0) and the
//     participants' spread, from the Bradley-Terry GLMM with participant and item random
//     intercepts (analysis/stats/bradley_terry_glmm.h): worth and bias_sd, the GLMM's
//     participant SD, a lean towards the pair's first condition as the GLMM has it;
//   - the side bias, side_sd: the spread of the participants' shares of left presses
//     beyond the binomial one, on the logit scale (method of moments, to first order;
//     0 when none shows);
//   - the lapse is 0: the GLMM has no lapse term, so a pilot's lapses are inside its
//     worths already (a lapse of its own would count them twice); the reaction times keep
//     the built-in values; the item SD has no place in the observer model (it is
//     reported, not simulated);
//   - for the paper's design (A against B, which the observer answers with its paper
//     model, not with worths) also intercept = worth_A - worth_B and the metric and
//     experience slopes 0: the pilot's preference, the same for every item.
// And the other way: the power model (pilot_power.h) of an observer for a design.

#include <string>
#include <vector>

#include "analysis/stats/bradley_terry_glmm.h"
#include "facestudy/formats/study_tables.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"
#include "runner/simulate/pilot_power.h"

namespace facestudy::simulate {

struct PilotObserverFit {
  ObserverModel model;
  std::vector<std::string> conditions;  // K, the design's, in order of first mention
  stats::BradleyTerryGlmmFit glmm;
  int participants = 0, trials = 0;  // of the pilot, in the design's pairs
};

// Throws InputError(file, 0, ...) for fewer than two participants or a pair of the design
// the pilot never shows (as FitPilot).
PilotObserverFit FitPilotObserver(const std::vector<formats::Trial>& pilot,
                                  const protocol::Protocol& protocol, const std::string& file);

// The power model of `model` for `protocol`'s design (pairs resolved): every item's
// log-odds of preferring a pair's first condition worth_a - worth_b, the spread between
// participants bias_sd, the lapse the model's.
PilotModel ObserverPowerModel(const ObserverModel& model, const protocol::Protocol& protocol);

}  // namespace facestudy::simulate
