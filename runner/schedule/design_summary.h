#pragma once
// What a protocol's design asks of a participant, before anyone runs it (`facestudy
// plan`): its conditions and condition pairs, trials per block, per participant and per
// pair, how the sides are balanced, and the session's length at the clips' durations.

#include <string>
#include <vector>

#include "runner/protocol/protocol.h"

namespace facestudy::schedule {

struct DesignSummary {
  std::string kind = "pairs", layout, question;  // the protocol's [design]
  std::vector<std::string> conditions;           // in the design's order
  std::vector<std::pair<std::string, std::string>> condition_pairs;
  int items = 0, blocks = 0;
  int trials_per_block = 0, trials_per_participant = 0;  // of the design; per participant
                                                         // with the catch trials
  int catch_per_block = 0;            // [catch]: catch trials beside trials_per_block; 0: none
  std::string catch_kind;             // "frozen" or "identical"; empty: none
  int trials_per_condition_pair = 0;  // items x blocks
  int rule = 1;                       // ScheduleRule
  double mean_clip_s = 0;             // s, over the pairs' movies (manifest durations)
  double session_s = 0;               // s: every trial's pair played once (catch trials too)
  // Checked on a sample participant's schedule: every pair shows its first condition on
  // the left in half of the blocks, and (rule 2) every block is balanced within.
  bool balanced_over_blocks = false, balanced_within_blocks = false;
  // A rating design's (acr, dcr, mushra): the conditions rated (in a MUSHRA trial with the
  // hidden reference and the anchors: its hidden clips), the reference, the questions.
  std::vector<std::string> rated;
  std::string reference;
  std::vector<std::string> questions;  // "id (scale)"
  std::string Report() const;          // several lines, for the terminal
  std::string RatingReport() const;    // Report's for a rating design
};

// `protocol` with its pairs resolved (ResolvePairs). Durations come from the stimulus
// manifest (duration_s, or frames / fps), 0 when it has none.
DesignSummary SummarizeDesign(const protocol::Protocol& protocol);

}  // namespace facestudy::schedule
