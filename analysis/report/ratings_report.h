#pragma once
// The report of a rating study (`facestudy analyze --ratings` or `--study` on one) as
// report.html and report.md, built once as a Document (report_document.h): the mean
// opinion scores with their intervals (figure and table per question), the differences
// to the reference with BS.1534's box plots where there is one, the mixed model's effects,
// the observer screening and the P.913 subject model, in words a reader of the study
// would use (the conditions and questions by the study's own names).

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/study/rating_consistency.h"
#include "analysis/study/rating_screening.h"
#include "analysis/study/rating_subjects.h"
#include "analysis/study/ratings.h"

namespace facestudy::report {

struct RatingsReportInput {
  const study::RatingsTable* table = nullptr;  // the ratings analysed (screened out left out)
  std::vector<study::Mos> mos, differences;    // differences: empty without a reference
  std::string reference;                       // the reference condition, or empty
  std::vector<study::RatingsModel> models;
  std::vector<study::ObserverScreening> screening;
  bool screened_out = true;  // the rejected observers were left out
  std::vector<study::SubjectModelResult> subjects;
  std::vector<study::Consistency> consistency = {};  // over repeated blocks; may be empty
};

// Writes report.html and report.md into `dir`, and mushra.png/.svg (the box plots) where
// there is a reference on a 0-100 scale; embeds mos.svg, which must be in `dir` already
// (WriteMosFigure). Throws what the writes throw.
void WriteRatingsReport(const RatingsReportInput& in, const std::filesystem::path& dir);

}  // namespace facestudy::report
