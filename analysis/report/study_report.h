#pragma once
// The report of a study analysis, written into one folder:
//   results.json        every statistic, machine readable
//   report.html         self-contained (figures inline), opens offline
//   report.md           the same for a repository or a lab notebook
//   *.csv               the tables: preference scores, expressions, correlations, blocks, side bias
//                       and every condition pair (pairs.csv, pair_report.h)
//   figure6.svg/.png    mean preference +- SEM per expression, significant bars highlighted,
//                       head speed on a second axis (the paper's Figure 6)
//   model_check.svg/.png  with a model check (the demo's): the paper's statistics
//                       beside the simulated studies' 95 % ranges (model_check_report.h)

#include <filesystem>
#include <string>

#include "analysis/report/model_check_report.h"
#include "analysis/study/study_analysis.h"

namespace facestudy::report {

struct ReportSummary {
  // Plain-text table of the paper's statistics beside ours; empty where the study does not
  // declare the paper's analysis.
  std::string paper_table;
  // The study's answer in plain text, one line per pair of conditions ("ours vs baseline:
  // 78 % [71, 84], BF10 = 412"), then who was excluded; what the console shows first.
  std::string headline;
  int files = 0;
};

// Writes the report into `dir` (created if needed; each file written atomically), with
// the section and `observer_check` key of `check` when given.
ReportSummary WriteStudyReport(const study::StudyResults& results, const std::filesystem::path& dir,
                               const ModelCheck* check = nullptr);

// The plain-text paper-versus-ours table (also printed by the CLI); empty without one.
std::string PaperTable(const study::StudyResults& results);
// ReportSummary::headline of `results`.
std::string Headline(const study::StudyResults& results);

}  // namespace facestudy::report
