#pragma once
// The analysis of every condition pair (analysis/study/pair_analysis.h) in a study report:
// its results.json member "pairs". Numbers that are not finite are null.

#include <nlohmann/json.hpp>

#include "analysis/study/pair_analysis.h"

namespace facestudy::report {

// {"tail": "two-sided" | "greater" | "less", "confidence", "items", "notes", "pairs": [{
// "first", "second", "participants", "overall": CELL, "items": [CELL, ...]}]}, each CELL
// {"item" (empty over items), "trials", "wins", "proportion", "proportion_ci": [low,
// high], "n", "mean", "sd", "t", "df", "p", "p_holm", "cohen_d", "cohen_d_ci": [low,
// high], "bf10", "bf_plus0", "bf_minus0"}; proportions are of the pair's first condition.
nlohmann::json PairAnalysisJson(const study::PairAnalysis& analysis);

}  // namespace facestudy::report
