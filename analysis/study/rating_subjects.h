#pragma once
// The subject model of ITU-T P.913 (stats/subject_model.h) of a table of ratings, per
// question: each participant's bias and inconsistency and each item x condition's
// quality, with 95 % intervals. What `analyze --ratings` writes beside the
// mean opinion scores: subject_model.csv and a section of ratings.md.

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/stats/subject_model.h"
#include "analysis/study/ratings.h"

namespace facestudy::study {

struct SubjectModelResult {
  std::string question;
  bool fitted = false;
  std::string not_fitted;  // why not, in words
  std::vector<std::string> participants;
  std::vector<std::pair<std::string, std::string>> stimuli;  // (item, condition)
  stats::SubjectModelFit fit;
};

// Per question of `t`, in its order: observers its participants, stimuli its item x
// condition cells. Not fitted (with why) for fewer than 2 participants
// or a participant with fewer than 2 ratings.
std::vector<SubjectModelResult> FitSubjectModels(const RatingsTable& t);

// Writes subject_model.csv into `dir` (question, parameter: quality | bias |
// inconsistency, participant, item, condition, estimate, se, ci_low, ci_high) and returns
// ratings.md's section: every participant's bias and inconsistency with its interval; the
// qualities are in the table.
std::string WriteSubjectModels(const std::vector<SubjectModelResult>& r,
                               const std::filesystem::path& dir);

}  // namespace facestudy::study
