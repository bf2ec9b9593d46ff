#pragma once
// Observer screening of ratings by ITU-R BT.500-14's procedure (Annex 1 to Part 2, 2.3.1),
// per question: for every presentation (item x condition; an observer's repeats of it
// averaged first), the mean, the standard deviation and the kurtosis
// beta2 = m4 / m2^2 of the observers' scores; the limit is 2 sd where the scores are
// normal (2 <= beta2 <= 4), sqrt(20) sd otherwise. Each observer counts P, the
// presentations scored at or above mean + limit, and Q, those at or below mean - limit; an
// observer is rejected when (P + Q) / presentations > 0.05 and |(P - Q) / (P + Q)| < 0.3
// (many outliers, on both sides: not a harsh or a lenient observer but an erratic one).

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/study/exclusion_rule.h"
#include "analysis/study/ratings.h"

namespace facestudy::study {

struct ObserverScreening {
  std::string rule = "BT.500";  // "BT.500", or "MUSHRA" (ScreenObserversMushra)
  std::string question, participant;
  int presentations = 0;     // the presentations the observer scored
  int above = 0, below = 0;  // P and Q
  bool rejected = false;
  double bound = 0;  // the rule's: a share of the presentations
};

// Per question, every observer of the table in the order first named. Presentations that
// fewer than 3 observers scored are left out (no spread to compare with).
std::vector<ObserverScreening> ScreenObserversBt500(const RatingsTable& t, double bound = 0.05);

// Writes screening.csv (question, participant, presentations, above, below, rejected) into
// `dir` and returns the section of ratings.md that says who was rejected and whether they
// were left out (`applied`).
std::string WriteScreening(const std::vector<ObserverScreening>& s, bool applied,
                           const std::filesystem::path& dir);

// BS.1534's post-screening of MUSHRA listeners, per question: an observer is rejected who
// rates the hidden reference (condition `reference`) below 90 in more than `bound` (BS.1534:
// 15 %) of the items he rated it in (presentations: those items; below: those below 90; above: 0).
// For ratings on a 0-100 scale.
std::vector<ObserverScreening> ScreenObserversMushra(const RatingsTable& t,
                                                     const std::string& reference,
                                                     double bound = 0.15);

// The screening rules to apply to `t`: its study's declared ones (RatingsTable::rules),
// else both at their standards (kBt500Rule 0.05, and kMushraRule 0.15 when `reference`
// is a condition rated on a 0-100 scale); each rule's observers in turn.
std::vector<ObserverScreening> ScreenObservers(const RatingsTable& t, const std::string& reference);

// exclusions.csv's rows (participant, rule, value, bound) of the observers `s` rejects: the
// rule's name (exclusions.h), the share outside (BT.500) or below 90 (MUSHRA), its bound.
std::vector<std::vector<std::string>> ScreeningExclusionRows(
    const std::vector<ObserverScreening>& s);

// `t` without the ratings of the observers rejected for their question.
RatingsTable WithoutRejected(const RatingsTable& t, const std::vector<ObserverScreening>& s);

}  // namespace facestudy::study
