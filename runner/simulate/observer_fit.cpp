#include "runner/simulate/observer_fit.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace facestudy::simulate {

namespace {

// The fitted parameters as an unconstrained vector (bias_sd on the log scale).
std::vector<double> ToVector(const ObserverModel& m) {
  return {m.intercept,    m.speed_slope, m.duration_slope, m.mesh_slope,
          m.movies_slope, m.games_gap,   m.graphics_gap,   std::log(std::max(1e-6, m.bias_sd))};
}

ObserverModel FromVector(ObserverModel m, const std::vector<double>& x) {
  m.intercept = x[0], m.speed_slope = x[1], m.duration_slope = x[2], m.mesh_slope = x[3];
  m.movies_slope = x[4], m.games_gap = x[5], m.graphics_gap = x[6], m.bias_sd = std::exp(x[7]);
  return m;
}

// g_k of the header and scale_k for a study of P participants and E expressions.
double Transform(int k, double v) {
  if (k == kSignificantExpressions) return v;
  if (k == kAnovaF) return std::log(std::max(1e-3, v));
  return std::atanh(std::clamp(v, -0.999, 0.999));
}

double Scale(int k, int P, int E) {
  if (k == kSignificantExpressions) return 1.5;
  if (k == kAnovaF) return 0.35;
  const bool over_items = k == kRDuration || k == kRHeadSpeed || k == kRMeshDifference;
  return 1 / std::sqrt(std::max(1, (over_items ? E : P) - 3));
}

}  // namespace

const std::vector<std::string>& FittedObserverParameters() {
  static const std::vector<std::string> kNames = {"intercept",    "speed_slope",  "duration_slope",
                                                  "mesh_slope",   "movies_slope", "games_gap",
                                                  "graphics_gap", "bias_sd"};
  return kNames;
}

double MomentLoss(const PaperStudySimulator& sim, const ObserverModel& m, int studies,
                  uint64_t first_seed) {
  std::array<double, kPaperStatisticCount> sum{}, n{};
  for (int s = 0; s < studies; ++s) {
    const StudyMoments v = sim.Study(m, first_seed + static_cast<uint64_t>(s));
    for (int k = 0; k < kPaperStatisticCount; ++k)
      if (std::isfinite(v[k])) sum[k] += Transform(k, v[k]), n[k] += 1;
  }
  double loss = 0;
  for (int k = 0; k < kPaperStatisticCount; ++k) {
    const PaperStatistic& st = PaperStatistics()[static_cast<size_t>(k)];
    if (!st.fitted) continue;
    // A statistic no study defines counts as far off (4 scales).
    const double d = n[k] > 0 ? (sum[k] / n[k] - Transform(k, st.paper)) /
                                    Scale(k, sim.participants(), sim.expressions())
                              : 4.0;
    loss += d * d;
  }
  return loss;
}

ObserverFit FitObserverToPaper(const PaperStudySimulator& sim, const ObserverModel& start,
                               const ObserverFitOptions& o,
                               const std::function<void(int, double)>& progress) {
  const size_t D = ToVector(start).size();
  ObserverFit fit;
  auto f = [&](const std::vector<double>& x) {
    ++fit.evaluations;
    return MomentLoss(sim, FromVector(start, x), o.studies, o.first_seed);
  };
  // Nelder-Mead (standard coefficients), a simplex of steps of 0.3 about the start.
  std::vector<std::vector<double>> x(D + 1, ToVector(start));
  for (size_t d = 0; d < D; ++d) x[d + 1][d] += 0.3;
  std::vector<double> fx(D + 1);
  for (size_t i = 0; i <= D; ++i) fx[i] = f(x[i]);
  fit.loss_start = fx[0];
  std::vector<size_t> order(D + 1);
  int reported = 0;
  while (fit.evaluations < o.evaluations) {
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return fx[a] < fx[b]; });
    const size_t best = order.front(), worst = order.back(), second = order[D - 1];
    if (fx[worst] - fx[best] < 1e-7) break;
    std::vector<double> c(D, 0.0);
    for (size_t i : order)
      if (i != worst)
        for (size_t d = 0; d < D; ++d) c[d] += x[i][d] / static_cast<double>(D);
    auto along = [&](double t) {
      std::vector<double> y(D);
      for (size_t d = 0; d < D; ++d) y[d] = c[d] + t * (x[worst][d] - c[d]);
      return y;
    };
    const std::vector<double> r = along(-1);
    const double fr = f(r);
    if (fr < fx[best]) {
      const std::vector<double> e = along(-2);
      const double fe = f(e);
      if (fe < fr)
        x[worst] = e, fx[worst] = fe;
      else
        x[worst] = r, fx[worst] = fr;
    } else if (fr < fx[second]) {
      x[worst] = r, fx[worst] = fr;
    } else {
      const std::vector<double> k = along(fr < fx[worst] ? -0.5 : 0.5);
      const double fk = f(k);
      if (fk < std::min(fr, fx[worst])) {
        x[worst] = k, fx[worst] = fk;
      } else {  // shrink towards the best
        for (size_t i = 0; i <= D; ++i)
          if (i != best) {
            for (size_t d = 0; d < D; ++d) x[i][d] = x[best][d] + 0.5 * (x[i][d] - x[best][d]);
            fx[i] = f(x[i]);
          }
      }
    }
    if (progress && fit.evaluations / 50 > reported)
      reported = fit.evaluations / 50,
      progress(fit.evaluations, *std::min_element(fx.begin(), fx.end()));
  }
  const size_t best = static_cast<size_t>(std::min_element(fx.begin(), fx.end()) - fx.begin());
  fit.model = FromVector(start, x[best]);
  fit.loss = fx[best];
  return fit;
}

}  // namespace facestudy::simulate
