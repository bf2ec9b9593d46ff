#include "cmd/solve_evaluate.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "analysis/report/json_number.h"
#include "cmd/commands.h"

namespace facestudy::cli {

namespace {

std::string EvaluationJson(const solve::Evaluation& ev) {
  using report::JsonNumber;
  nlohmann::json j;
  j["basis"] = ev.basis;
  j["marker_noise_mm"] = ev.noise_mm;
  j["median_correlation_a"] = ev.median_correlation_a;
  j["median_rmse_a"] = ev.median_rmse_a;
  j["median_residual_mm_a"] = ev.median_residual_a;
  j["median_jitter_ratio_a"] = ev.median_jitter_ratio_a;
  for (const auto& e : ev.expressions)
    j["expressions"].push_back({{"name", e.name},
                                {"technique", e.technique},
                                {"aus_scored", e.aus_scored},
                                {"au_correlation_median", JsonNumber(e.au_correlation_median)},
                                {"au_rmse_median", JsonNumber(e.au_rmse_median)},
                                {"residual_mm_rms", JsonNumber(e.residual_mm_rms)},
                                {"jitter", JsonNumber(e.jitter)},
                                {"truth_jitter", JsonNumber(e.truth_jitter)},
                                {"jitter_ratio", JsonNumber(e.jitter_ratio)}});
  return j.dump(2);
}

}  // namespace

void RunSolveEvaluate(const std::string& actors, const solve::EvaluationOptions& options,
                      bool json) {
  const solve::Evaluation ev = solve::EvaluateOnActors(actors, options);
  PrintWarnings(actors, ev.warnings);
  if (json) {
    std::printf("%s\n", EvaluationJson(ev).c_str());
    return;
  }
  std::printf("common basis (%zu AUs):", ev.basis.size());
  for (const auto& b : ev.basis) std::printf(" %s", b.c_str());
  std::printf("\n%s", ev.Table().c_str());
}

}  // namespace facestudy::cli
