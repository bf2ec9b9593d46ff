#pragma once
// The analysis of ratings (ITU-T P.910's ACR and DCR, a 0-100 slider): a lab's table of
// ratings, one row a rating, read as it is, then per question
//   - the mean opinion score (MOS) per condition and per item x condition with its 95 %
//     interval, Student t over participants (each participant's mean of the condition's
//     ratings first, so that a participant counts once: R's t.test on those means);
//   - for ratings on whole points, the cumulative link mixed model (stats/clmm.h: logit
//     link, the condition as fixed effect against the first condition, random intercepts
//     for participant and item), as R's ordinal::clmm fits it; for others (a slider's),
//     the linear mixed model of the same terms by REML (stats/lmm.h), as lme4::lmer does.
//
// The table (CSV or TSV): columns participant, item, condition, rating (a number), and
// optionally question (one analysis each; empty: "rating") and block (a whole number from
// 1: each participant's consistency over blocks). Conditions keep the order in
// which the table first names them; the first is the model's reference.

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/study/exclusion_rule.h"

#include "analysis/stats/clmm.h"
#include "analysis/stats/lmm.h"

namespace facestudy::study {

struct Rating {
  std::string participant, item, condition, question;
  double value = 0;
  int line = 0;   // of the table
  int block = 0;  // the block it was given in (1 ..); 0: not known
};

struct RatingsTable {
  std::string file;
  std::vector<Rating> ratings;
  std::vector<std::string> questions, conditions;  // in the order first named
  // The condition the others are judged against, when the study's design names one (a
  // DCR or MUSHRA study's reference, its hidden reference among the rated); else empty.
  std::string reference = {};
  // The study's declared screening rules (exclusion_rule.h: kBt500Rule, kMushraRule), with
  // their bounds; empty: none declared (rating_screening.h ScreenObservers).
  std::vector<ExclusionRule> rules = {};
};

// Reads the table. Throws InputError(file, line, ...) for: missing columns, an empty
// participant, item or condition, a rating that is not a finite number, no rows, and one
// condition only (nothing to compare).
RatingsTable ReadRatings(const std::filesystem::path& path);

// One mean opinion score: of a condition (item empty) or of an item x condition.
struct Mos {
  std::string question, condition, item;
  int participants = 0;                              // n of the t interval
  double mean = 0, sd = 0, ci_low = 0, ci_high = 0;  // the rating's unit; NaN interval for n < 2
};

// Per question: every condition's MOS, then every item x condition's (items in the order
// first named), 95 % intervals.
std::vector<Mos> MeanOpinionScores(const RatingsTable& t);

// Per question, each condition's difference to `reference` (a condition of the table: the
// hidden reference of MUSHRA, or ACR-HR's reference, whose DMOS is this difference + 5):
// per participant the mean over items of the condition's rating less the reference's of
// the same item (repeats averaged first), then the t interval over participants; item
// empty. Items a participant did not rate in both are left out.
std::vector<Mos> DifferencesToReference(const RatingsTable& t, const std::string& reference);

// Writes mos_differences.csv (question, condition, participants, difference, sd, ci_low,
// ci_high) into `dir` and returns its section of ratings.md.
std::string WriteDifferences(const std::vector<Mos>& differences, const std::string& reference,
                             const std::filesystem::path& dir);

// The model of one question's ratings.
struct RatingsModel {
  std::string question;
  bool fitted = false;
  std::string not_fitted;               // why not, for people: "the ratings are not whole points"
  int lowest_point = 0, points = 0;     // the scale: categories lowest .. lowest + points - 1
  std::vector<std::string> conditions;  // the reference first; beta is of the others
  stats::ClmmFit fit;
  bool linear = false;  // fitted as the linear mixed model (lmm), not the ordinal one
  stats::LmmFit lmm;
  int participants = 0, items = 0, ratings = 0;
};

// Per question the cumulative link mixed model of whole points (2 to 101 of them), else
// the linear mixed model (RatingsModel::not_fitted where every rating is the same).
std::vector<RatingsModel> FitRatingModels(const RatingsTable& t);

// Writes into `dir`: mos.csv (question, condition, participants, mos, sd, ci_low, ci_high),
// mos_items.csv (with item), model.csv (question, term, estimate, se, z, p: the
// thresholds, each condition against the reference, the two sds) and ratings.md (the
// tables for people). Returns the text printed by `facestudy analyze --ratings`.
// `more_md` (the screening's section) is appended to ratings.md.
std::string WriteRatingsResults(const RatingsTable& t, const std::vector<Mos>& mos,
                                const std::vector<RatingsModel>& models,
                                const std::filesystem::path& dir, const std::string& more_md = {});

}  // namespace facestudy::study
