#pragma once
// Exclusion rules declared before the study ([exclusion] in the protocol), applied to a
// study's trials before any analysis: which participants are left out, and why.
//
// The rules, each with its bound (a participant breaking any one is excluded). "below"
// and "above" are strict: a value equal to the bound is kept.
//   catch_correct_below      fraction 0-1: share of the catch trials answered right below it
//   median_rt_below          s, > 0: median response time of the non-catch trials below it
//                            (trials without a response time, NaN, left out)
//   one_side_above           fraction 0.5-1: the larger share of left or right presses,
//                            over the non-catch trials, above it
//   early_answers_above      fraction 0-1: share of the non-catch trials answered before the
//                            clips had played once (rt_s below the item's duration_s, from
//                            tables.metrics) above it; trials without a response time or
//                            of an item without a duration are not counted
//   focus_losses_above       count >= 0: times the page lost focus over the session (the
//                            sum of Trial::focus_lost over the trials that record it) above it
//   dropped_refreshes_above  fraction 0-1: share of the trials recording refreshes that
//                            dropped one (Trial::refreshes_dropped > 0) above it (the
//                            browser's timing marked poor)
//   bt500_outside_above      fraction 0-1 (a rating study's; BT.500's is 0.05): share of
//                            the presentations whose score lies outside the observers'
//                            limit, on both sides alike, above it (rating_screening.h)
//   hidden_reference_below_90_above
//                            fraction 0-1 (a 0-100 rating study with a reference; BS.1534's
//                            is 0.15): share of the items whose hidden reference the
//                            observer rated below 90, above it
// The last two are applied by the ratings analysis; a study of choices has no data for
// them. A participant without data for a rule (no catch trial, no response time, ...) is
// not excluded by it.

#include <string>
#include <vector>

#include "analysis/study/exclusion_rule.h"
#include "analysis/study/study_tables.h"

namespace facestudy::study {

// One participant excluded by one rule: the participant's value and the rule's bound.
struct Exclusion {
  std::string participant, rule;
  double value = 0, bound = 0;
};

struct ExclusionResult {
  StudyTables kept;                   // the tables without the excluded participants' rows
  std::vector<Exclusion> exclusions;  // every rule broken, participants in trial order
  std::vector<std::string> excluded;  // the participants left out, each once, in trial order
  int participants_before = 0, participants_after = 0;
  int catch_trials = 0;  // catch trials removed from `kept` (never analysed), each trial once
                         // however many questions it asked
  std::vector<std::string> notes;  // what the rules noticed (also appended to kept.notes)
};

// Applies `rules` to `tables`: a rule whose data the tables lack (no catch trials, no
// focus counts, no item durations) excludes nobody and says so in kept.notes ("no trial
// records focus losses: focus_losses_above excludes nobody"), and so does a rule some
// participants lack data for (naming them). A participant breaking several rules gets
// one Exclusion per rule, in the order of `rules`. Catch trials (Trial::catch_correct >=
// 0) are always removed from `kept`, rules or none. Participants are counted from the
// trials. Throws std::invalid_argument (CheckExclusionRule's words) for a rule that is
// not valid: a reader has checked it before.
ExclusionResult ApplyExclusions(const StudyTables& tables, const std::vector<ExclusionRule>& rules);

// What `analyze` prints first: "18 trials, 2 participants, 2 expressions, 2 blocks" of the
// trials analysed; where catch trials or excluded participants were left out of
// `tables.trials`, the trials and participants are those analysed, and what was stored
// follows: "8 trials, 2 participants, 2 expressions, 2 blocks (of 18 trials and 3
// participants stored: 6 catch trials left out, 1 participant excluded)".
std::string AnalysedCountsText(const std::vector<Trial>& trials, const ExclusionResult* exclusion,
                               size_t expressions, size_t blocks);

}  // namespace facestudy::study
