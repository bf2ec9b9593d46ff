#pragma once
// Power by simulation: whole studies of simulated observers (the model of observer.h)
// analysed as the paper does: per-expression one-tailed t tests against 0.5 and the
// repeated-measures ANOVA over expressions, at alpha. In memory, no store; the side of
// A is irrelevant to these tests and is not simulated.

#include <cstdint>
#include <string>
#include <vector>

#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"

namespace facestudy::simulate {

struct PowerPoint {
  int participants = 0;
  std::vector<double> expression_power;  // per pair of the protocol
  double anova_power = 0;
  double any_expression_power = 0;  // at least one expression significant
};

struct PowerOptions {
  std::vector<int> participants;  // sample sizes
  int simulations = 1000;
  uint64_t seed = 1;
  double alpha = 0.05;
  ObserverModel model;
};

// The protocol's pairs must be resolved (head speeds come from its stimulus manifest).
std::vector<PowerPoint> EstimatePower(const protocol::Protocol& p, const PowerOptions& options);

}  // namespace facestudy::simulate
