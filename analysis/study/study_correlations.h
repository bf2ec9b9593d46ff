#pragma once
// The correlations of a study's analysis, as its plan declares them (analysis_plan.h) or,
// without a declaration, as its data allows: over items, the preference for the first
// condition with each stimulus metric the set has a value of; over participants, each
// number or scale item of the questionnaire with the participant's mean preference. A
// correlation whose data has no value is left out with a note, never shown with n = 0.

#include "analysis/study/study_analysis.h"

namespace facestudy::study {

// Appends R.correlations (and R.notes) for `tables` (the one pair's trials analysed),
// with R.participants, R.expressions, R.preference and R.per_expression filled; sets
// R.head_speed_mm_s (mm/s per expression, NaN without metrics). Item-level rows are
// x = "preference", y = the metric or covariate; a questionnaire item against the
// preference is x = the item, y = "preference"; two items are x, y as declared, an
// indicator "ITEM=LEVEL" named LEVEL.
void CorrelateStudy(const StudyTables& tables, StudyResults& R);

}  // namespace facestudy::study
