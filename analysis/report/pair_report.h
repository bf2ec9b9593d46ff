#pragma once
// The analysis of every condition pair (analysis/study/pair_analysis.h) in a study report:
// its results.json member "pairs", its section of the report ("Every pair of conditions",
// the table a lab publishes) and its table pairs.csv. Numbers that are not finite are
// null in JSON, empty in CSV and "undefined" (ReportNumber) in the report.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/report/report_document.h"
#include "analysis/study/pair_analysis.h"

namespace facestudy::report {

// {"tail": "two-sided" | "greater" | "less", "confidence", "items", "notes", "pairs": [{
// "first", "second", "participants", "overall": CELL, "items": [CELL, ...]}]}, each CELL
// {"item" (empty over items), "trials", "wins", "proportion", "proportion_ci": [low,
// high], "n", "mean", "sd", "t", "df", "p", "p_adjusted", "cohen_d", "cohen_d_ci": [low,
// high], "bf10", "bf_plus0", "bf_minus0"}; proportions are of the pair's first condition.
nlohmann::json PairAnalysisJson(const study::PairAnalysis& analysis);

// Appends the section "Every pair of conditions" to `doc`: a paragraph saying what is
// tested (the tail in words, the intervals' level), one row per pair over items ("ours vs
// baseline", trials, the first condition's share in percent with its exact interval
// "78 % [71, 84]", t, df, p with the declared tail, Cohen's d with its interval, the Bayes
// factor of the tail: BF10 two-tailed, BF+0 toward the first, BF-0 toward the second,
// Holm-corrected p; rows with Holm p < .05 marked), then a table of the share per item
// (rows: the items with trials of some pair, in the analysis's order; columns: the
// pairs), then the analysis's notes. Nothing is added for an analysis without pairs.
// `heading`: the section's title ("Every pair of conditions" unless a question's).
void AddPairReport(const study::PairAnalysis& analysis, Document& doc,
                   const std::string& heading = "Every pair of conditions");

// One pair's cell as labs publish it: its first condition's share with the exact
// interval and the Bayes factor of the pair's tail ("78 % [71, 84], BF10 = 412").
std::string PairCellSummary(const study::PairResult& pair, const study::PairCell& cell);

// pairs.csv: a header row (pair_first, pair_second, item, trials, wins, share, ci_low,
// ci_high, t, df, p, p_adjusted, d, bf10, bf_plus0, bf_minus0), then per pair its row over
// items (item "all") and one row per item with trials. share, ci_low and ci_high are
// fractions in [0, 1] of the pair's first condition; p is of the declared tail; numbers
// "%.6g", empty where not finite.
std::vector<std::vector<std::string>> PairCsvRows(const study::PairAnalysis& analysis);

// One line per pair, as labs publish it: "ours vs baseline: 78 % [71, 84], BF10 = 412,
// p (Holm) = 0.003" (the Bayes factor of the pair's tail), each ending in a newline.
std::string PairHeadlines(const study::PairAnalysis& analysis);

}  // namespace facestudy::report
