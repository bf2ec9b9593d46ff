#pragma once
// The observer file's [rater] table (observer_file.h), the rater model of rating designs
// (rater.h). Keys, each optional (a missing one keeps RaterModel's default):
//   [rater]            bias_sd, inconsistency, inconsistency_spread, item_sd (fractions of
//                      the scale, >= 0), rt_mu, rt_sigma, rt_tau (s; sigma and tau >= 0)
//   [rater.quality]    NAME = Q: a condition's quality, a fraction of the scale (0 to 1)
//   [rater.quality.QUESTION]  NAME = Q: one question's, over [rater.quality]
// Whether the protocol rates those conditions and asks those questions is checked when a
// simulation starts (CheckQualities), not here.

#include <ostream>
#include <string>

#include <toml++/toml.h>

#include "runner/simulate/rater.h"

namespace facestudy::simulate {

// Reads table `t` (the file's [rater]) into `m`. Throws InputError(file, line, ...) for an
// unknown key, a value that is not a finite number or is out of its range, a quality that
// is not a number from 0 to 1, or a [rater.quality.QUESTION] entry that is not a table of
// them.
void ReadRaterTable(const toml::table& t, const std::string& file, RaterModel& m);

// Writes `m` as a [rater] table (and its quality tables) to `out`, ReadRaterTable's
// input.
void WriteRaterTable(const RaterModel& m, std::ostream& out);

}  // namespace facestudy::simulate
