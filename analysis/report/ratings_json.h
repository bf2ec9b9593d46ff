#pragma once
// results.json of a rating study (`facestudy analyze --ratings` or `--study` on one): what
// the report shows, for a program to read: the table's counts, every condition's mean
// opinion score and difference to the reference with their intervals, each question's
// mixed model (its terms with estimates, standard errors and p values, its sds), the
// observers the screening rejected, the P.913 subject model's biases and inconsistencies,
// and each participant's consistency over repeated blocks. A number that is not finite is
// null.

#include <filesystem>

#include "analysis/report/ratings_report.h"

namespace facestudy::report {

// Writes results.json into `dir` (atomically).
void WriteRatingsJson(const RatingsReportInput& in, const std::filesystem::path& dir);

}  // namespace facestudy::report
