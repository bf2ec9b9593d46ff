#pragma once
// A plot panel of decomposition weights over time (one series per basis element), for
// the Figure-5 plots of `solve --plot` and `stimuli`.

#include <string>

#include "analysis/report/line_plot.h"
#include "stimuli/solve/decompose.h"

namespace facestudy::cli {

inline report::Panel WeightPanel(const solve::Decomposition& d, double rate_hz,
                                 const std::string& title) {
  report::Panel p{title, "time (s)", "morph weight", {}};
  for (Eigen::Index k = 0; k < d.weights.rows(); ++k) {
    report::Series s{d.labels[static_cast<size_t>(k)], {}, {}};
    for (Eigen::Index f = 0; f < d.weights.cols(); ++f)
      s.x.push_back(f / rate_hz), s.y.push_back(d.weights(k, f));
    p.series.push_back(std::move(s));
  }
  return p;
}

}  // namespace facestudy::cli
