#pragma once
// The report of a study analysis, written into one folder:
//   results.json        every statistic, machine readable
//   report.html         self-contained (figures inline), opens offline
//   report.md           the same for a repository or a lab notebook
//   *.csv               the tables: preference scores, expressions, correlations, blocks, side bias
//   figure6.svg/.png    mean preference +- SEM per expression, significant bars highlighted,
//                       head speed on a second axis (the paper's Figure 6)

#include <filesystem>
#include <string>

#include "analysis/study/study_analysis.h"

namespace facestudy::report {

struct ReportSummary {
  std::string paper_table;  // plain-text table of the paper's statistics beside ours
  int files = 0;
};

// Writes the report into `dir` (created if needed; each file written atomically).
ReportSummary WriteStudyReport(const study::StudyResults& results,
                               const std::filesystem::path& dir);

// The plain-text paper-versus-ours table (also printed by the CLI).
std::string PaperTable(const study::StudyResults& results);

}  // namespace facestudy::report
