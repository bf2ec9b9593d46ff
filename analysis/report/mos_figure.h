#pragma once
// The figure of mean opinion scores: per question a panel of bars, one per condition in
// the table's order, the bar's height its MOS and a whisker its 95 % interval (Student t
// over participants), on the ratings' scale from its lowest to its highest rating.

#include <filesystem>
#include <vector>

#include "analysis/study/ratings.h"

namespace facestudy::report {

// Writes `stem`.png and `stem`.svg (stem: a path without extension) of the MOS of every
// condition (the entries of `mos` without an item) of each question of `t`.
void WriteMosFigure(const study::RatingsTable& t, const std::vector<study::Mos>& mos,
                    const std::filesystem::path& stem);

}  // namespace facestudy::report
