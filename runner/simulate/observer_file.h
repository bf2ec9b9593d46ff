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

#include <filesystem>
#include <string>

#include "runner/simulate/observer.h"

namespace facestudy::simulate {

// Throws InputError(path, line, ...) for a missing file, invalid TOML, an unknown table or
// key, a value that is not a finite number, or one out of its range.
ObserverModel ReadObserverModel(const std::filesystem::path& path);

// Writes `model` to `path` atomically, `comment` (lines, each written after "# ") first.
void WriteObserverModel(const ObserverModel& model, const std::filesystem::path& path,
                        const std::string& comment = {});

}  // namespace facestudy::simulate
