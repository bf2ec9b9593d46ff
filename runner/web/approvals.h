#pragma once
// `facestudy approvals`: the Prolific submissions of a study to approve, and those a lab
// may want to look at first. From the study's store (finished, device check, trials) and
// its exclusion rules ([exclusion]), and <study>/prolific_ids.csv, the only place that
// holds the Prolific ids (prolific_ids.h).

#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::web {

struct ApprovalsOptions {
  std::filesystem::path study;     // the study folder
  std::filesystem::path protocol;  // its rules from this protocol; empty: the recorded ones
  std::filesystem::path out;       // where the two CSVs go; empty: the study folder
};

struct Review {
  std::string prolific_pid, participant;  // the Prolific id and the pseudonym
  std::string reason;                     // "excluded", "screened out", "did not finish"
  std::string detail;  // the rule and value, the device check's finding, the trials done
};

struct ApprovalsSummary {
  std::vector<std::string> approve;  // Prolific ids: finished and not excluded
  std::vector<Review> review;        // every other Prolific participant
  std::filesystem::path approve_csv, review_csv;
  // "<n> submissions to approve (<approve_csv>); <m> to review first (<review_csv>): <k>
  // excluded, ..." in words.
  std::string BriefReport() const;
};

// Writes <out>/approve.csv (participant_id: one Prolific id a row, what Prolific's bulk
// approval takes) and <out>/review.csv (participant_id, participant, reason, detail), both
// mode 0600 (they hold Prolific ids), each whole or not at all. Throws InputError for a
// study folder without a study, a study without Prolific participants
// (prolific_ids.csv), a broken protocol or file.
ApprovalsSummary WriteApprovals(const ApprovalsOptions& options);

}  // namespace facestudy::web
