#pragma once
// Simulated raters for the rating designs (acr, dcr, slider questions, mushra): the
// subject model of ITU-T P.913 (Li and Bampis; analysis/stats/subject_model.h) used as the
// generator. Rater i's opinion of condition c of item j is
//   u = quality[c] + e[j] + delta[i] + nu[i] X,   X ~ N(0, 1),
//   e[j] ~ N(0, item_sd) (the item's own quality, the same for every rater of a study),
//   delta[i] ~ N(0, bias_sd) (the rater's bias), nu[i] = inconsistency exp(spread Z),
// everything in fractions of the question's scale (0: its lowest point or min, 1: its
// highest point or max), so that one model suits P.910's 1-5 and a 0-100 slider: a
// quality of 0.75 is a MOS of 4 on 1-5 and 75 on the slider. The opinion becomes a rating
// by the scale's thresholds: a categorical scale's nearest point (thresholds half-way
// between points, the ends open), a slider's value clamped to its range and rounded to
// a thousandth of its range. An inattentive rater rates uniformly at random over the scale, fast.
// The time to submit is ex-Gaussian, N(rt_mu, rt_sigma) + Exp(rt_tau) s, at least 0.5 s;
// the first move comes after 20 to 60 % of it.
//
// A condition the model does not name has quality kDefaultQuality, except a MUSHRA
// study's hidden reference (kReferenceQuality) and its anchors (kAnchorQuality).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "facestudy/common/random.h"
#include "runner/protocol/protocol.h"
#include "runner/store/study_store.h"

namespace facestudy::simulate {

struct ObserverModel;  // observer.h, which holds a RaterModel

inline constexpr double kDefaultQuality = 0.5;
inline constexpr double kReferenceQuality = 0.95;
inline constexpr double kAnchorQuality = 0.2;

struct RaterModel {
  double bias_sd = 0.1;               // fraction of the scale, >= 0
  double inconsistency = 0.18;        // the median rater's nu, fraction of the scale, >= 0
  double inconsistency_spread = 0.3;  // sd of log nu between raters, >= 0
  double item_sd = 0.05;              // fraction of the scale, >= 0
  double rt_mu = 2.5, rt_sigma = 0.6, rt_tau = 1.5;  // s, the time to submit a rating
  std::map<std::string, double> quality;             // condition -> quality, fraction of the scale
  // Question id -> condition -> quality, over `quality` for that question.
  std::map<std::string, std::map<std::string, double>> question_quality = {};
  // Whether any of the above differs from the built-in model (written to an observer
  // file's [rater] table only then).
  bool Differs() const;
};

// The quality (fraction of the scale) of `condition` for question `question` of `p`'s
// design: question_quality, then quality, then the defaults above.
double QualityOf(const RaterModel& m, const protocol::Protocol& p, const std::string& question,
                 const std::string& condition);

// `model` with the qualities of `items`: "NAME=Q" for every question, "QUESTION:NAME=Q"
// for one, Q a finite number from 0 to 1, NAME a condition the design rates (its hidden
// reference and anchors included). Throws InputError(`quality`) for an item that is not
// NAME=Q, a Q out of 0 to 1, an unknown condition or question.
RaterModel WithQualities(const std::vector<std::string>& items, const protocol::Protocol& p,
                         RaterModel model);
// Throws InputError(file or "observer", 0) for a quality of `model` that names a condition
// or question `p`'s design lacks.
void CheckQualities(const RaterModel& model, const protocol::Protocol& p, const std::string& file);

// One simulated rater: bias and inconsistency, fractions of the scale.
struct Rater {
  double bias = 0, inconsistency = 0;
};
// Rater `index` (from 1) of a simulation with `seed`.
Rater DrawRater(const RaterModel& m, uint64_t seed, int index);
// Item `item`'s own quality offset e[j] (fraction of the scale) in a simulation with `seed`.
double ItemOffset(const RaterModel& m, uint64_t seed, const std::string& item);

// The rating of `rater` on `scale` for an opinion `u` (fraction of the scale) by the
// thresholds above: a value the scale Takes.
double RatingOnScale(const protocol::Scale& scale, double u);

// One rating of `rater`: quality `q` + `item_offset` + bias + inconsistency noise from
// `rng`, on `scale`, with its times (s); an inattentive rater's instead. Plays 1, watched 1.
store::RatingRecord DrawRating(const RaterModel& m, const Rater& rater, double q,
                               double item_offset, const protocol::Scale& scale, bool inattentive,
                               Random& rng);

struct RatingSimulationSummary {
  int participants = 0, trials = 0, ratings = 0;  // new this run
  int inattentive = 0;
  std::vector<std::string> questions;     // Q, the design's order
  std::vector<std::string> conditions;    // C, the order first rated
  std::vector<std::vector<double>> mean;  // Q x C, the mean rating, scale units
  std::string study;                      // the store's file
  // "SIMULATED raters (not real data): 19 new, 72 trials, 72 ratings\nmean rating: ours
  // 3.81, theirs 3.02\nstudy: STUDY", a line of means per question ("quality: ours ...").
  std::string BriefReport() const;
};

// Runs `participants` simulated raters ("S01", ...) of `protocol` (pairs resolved, a
// rating design) through its real schedule and session into `store`, each answering the
// questionnaire as Simulate does (the observer model `observer`). The same seed gives
// identical data; finished participants are skipped. `inattentive` as Simulate's.
RatingSimulationSummary SimulateRatings(const protocol::Protocol& protocol,
                                        store::StudyStore& store, int participants, uint64_t seed,
                                        const RaterModel& model, const ObserverModel& observer,
                                        double inattentive = 0);

}  // namespace facestudy::simulate
