#pragma once
// The box plots of a 0-100 rating study as ITU-R BS.1534 draws its results: per question a
// panel, per condition (in the table's order) a box of its ratings (every participant's
// rating of every item): the median as a line, the box from the first to the third
// quartile, whiskers to the farthest rating within 1.5 box lengths, the ratings beyond as
// dots; behind them the scale's five labelled bands, Bad (0-20) to Excellent (80-100).

#include <filesystem>
#include <string>

#include "analysis/study/ratings.h"

namespace facestudy::report {

// The five numbers of a box: its whiskers' ends, quartiles and median (quantiles by
// linear interpolation between order statistics, R's type 7); `values` not empty.
struct BoxStats {
  double low = 0, q1 = 0, median = 0, q3 = 0, high = 0;
  std::vector<double> outliers;
};
BoxStats BoxOf(std::vector<double> values);

// Writes `stem`.png and `stem`.svg (stem: a path without extension) of the ratings of `t`.
void WriteMushraFigure(const study::RatingsTable& t, const std::filesystem::path& stem);

}  // namespace facestudy::report
