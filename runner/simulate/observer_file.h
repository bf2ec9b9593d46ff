#pragma once
// The observer model as a TOML file a user can read, edit and pass back
// (`--observer FILE`): what `facestudy observer fit` writes, and what `simulate`,
// `power` and `observer check` read. Tables and keys (every key optional; a missing one
// keeps the built-in default of ObserverModel):
//   [preference]    intercept, speed_slope, duration_slope, mesh_slope, movies_slope
//                   (log-odds of preferring A; slopes per SD of the metric, per rating
//                   point), bias_sd (log-odds, >= 0), lapse (0 to 1)
//   [side]          side_sd (log-odds of pressing left, >= 0)
//   [questionnaire] games_gap, graphics_gap (rating points, men over women)
//   [reaction_time] mu, sigma, tau (s; sigma and tau >= 0)
//   [worth]         NAME = LOGODDS, one per condition of designs other than A against B
//   [worth.QUESTION] NAME = LOGODDS: a question's own worths (a design of several
//                   questions), over [worth] for that question's answers
//   [answers.ITEM]  how every simulated participant answers questionnaire item ITEM (its
//                   id), either "ANSWER" = WEIGHT for a choice or scale item (relative
//                   weights, each >= 0, at least one > 0; an answer not named is never
//                   given), or mean and sd for a number item (in its unit, sd >= 0;
//                   drawn, rounded to a whole number, clamped to the item's range):
//                     [answers.experience]      [answers.age]
//                     "1" = 0.1                 mean = 31
//                     "5" = 0.4                 sd = 6
//                   An item without a table is answered from its declared type
//                   (observer.h, SimulatedAnswer). Whether the protocol has the item and
//                   the item takes those answers is checked when a simulation starts
//                   (CheckModelAnswers), not here.
//   [rater], [rater.quality]  how simulated participants rate the clips of a rating
//                   design (rater_file.h)

#include <filesystem>
#include <string>

#include "runner/simulate/observer.h"

namespace facestudy::simulate {

// Throws InputError(path, line, ...) for a missing file, invalid TOML, an unknown table or
// key, a value that is not a finite number, or one out of its range; for an [answers]
// entry that is not a table, a negative weight, weights all 0, weights beside a mean or
// sd, a mean without an sd or the reverse, or sd < 0. The model's `file` is `path`.
ObserverModel ReadObserverModel(const std::filesystem::path& path);

// Writes `model` to `path` atomically, `comment` (lines, each written after "# ") first;
// its answers as [answers.ITEM] tables when it has any (ReadObserverModel reads it back).
void WriteObserverModel(const ObserverModel& model, const std::filesystem::path& path,
                        const std::string& comment = {});

}  // namespace facestudy::simulate
