#include "stimuli/mocap/gap_fill.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "facestudy/common/number_text.h"

namespace facestudy::mocap {

namespace {

// Natural cubic spline through (x[i], y[i]) (x increasing), evaluated at `at`.
double SplineAt(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const size_t n = x.size();
  if (n == 1) return y[0];
  if (n == 2) return y[0] + (y[1] - y[0]) * (at - x[0]) / (x[1] - x[0]);
  // Second derivatives m by the tridiagonal system of the natural spline (m0 = mn-1 = 0).
  std::vector<double> h(n - 1), m(n, 0.0), diag(n, 0.0), rhs(n, 0.0), sup(n, 0.0);
  for (size_t i = 0; i + 1 < n; ++i) h[i] = x[i + 1] - x[i];
  for (size_t i = 1; i + 1 < n; ++i) {
    diag[i] = 2 * (h[i - 1] + h[i]);
    sup[i] = h[i];
    rhs[i] = 6 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]);
  }
  // Thomas algorithm on rows 1..n-2.
  for (size_t i = 2; i + 1 < n; ++i) {
    const double w = h[i - 1] / diag[i - 1];
    diag[i] -= w * sup[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  for (size_t i = n - 2; i >= 1; --i) {
    m[i] = (rhs[i] - (i + 2 < n ? sup[i] * m[i + 1] : 0.0)) / diag[i];
    if (i == 1) break;
  }
  size_t k = 0;
  while (k + 2 < n && at > x[k + 1]) ++k;
  const double a = (x[k + 1] - at) / h[k], b = (at - x[k]) / h[k];
  return a * y[k] + b * y[k + 1] +
         ((a * a * a - a) * m[k] + (b * b * b - b) * m[k + 1]) * h[k] * h[k] / 6.0;
}

}  // namespace

long GapFillReport::filled_samples() const {
  long n = 0;
  for (const auto& e : filled) n += e.gap.length;
  return n;
}

long GapFillReport::left_samples() const {
  long n = 0;
  for (const auto& e : left) n += e.gap.length;
  return n;
}

std::string GapFillReport::BriefReport() const {
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "filled %zu gaps (%ld samples), left %zu gaps (%ld samples) missing", filled.size(),
                filled_samples(), left.size(), left_samples());
  return buf;
}

bool GapFillOptions::IsValid(std::string* error) const {
  if (max_gap_s >= 0 && max_gap_s <= kMaxGapS) return true;
  *error = "max_gap_s must be 0 to " + NumberText("%g", kMaxGapS) + " seconds, not " +
           NumberText("%g", max_gap_s);
  return false;
}

GapFillReport FillGaps(MarkerSequence& seq, const GapFillOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument(error);
  GapFillReport report;
  // In double until it is known to fit: a rate of 1e6 Hz times an hour is no int.
  const double frames_limit = std::floor(options.max_gap_s * seq.rate_hz + 1e-9);
  const int limit = frames_limit < 1e9 ? static_cast<int>(frames_limit) : 1'000'000'000;
  constexpr int kContext = 12;
  for (const Gap& g : FindGaps(seq)) {
    if (g.length == seq.frames()) {
      report.left.push_back({g, seq.labels[g.marker], "marker has no valid sample"});
      continue;
    }
    if (g.first == 0) {
      report.left.push_back({g, seq.labels[g.marker], "at the start of the take"});
      continue;
    }
    if (g.first + g.length == seq.frames()) {
      report.left.push_back({g, seq.labels[g.marker], "at the end of the take"});
      continue;
    }
    if (g.length > limit) {
      report.left.push_back(
          {g, seq.labels[g.marker], "longer than " + std::to_string(limit) + " frames"});
      continue;
    }
    std::vector<double> x;
    std::vector<Eigen::Vector3d> y;
    for (int f = g.first - 1, n = 0; f >= 0 && n < kContext; --f)
      if (!seq.missing(f, g.marker))
        x.insert(x.begin(), f), y.insert(y.begin(), seq.at(f, g.marker)), ++n;
    for (int f = g.first + g.length, n = 0; f < seq.frames() && n < kContext; ++f)
      if (!seq.missing(f, g.marker)) x.push_back(f), y.push_back(seq.at(f, g.marker)), ++n;
    std::vector<double> c(x.size());
    for (int k = 0; k < 3; ++k) {
      for (size_t i = 0; i < x.size(); ++i) c[i] = y[i][k];
      for (int f = g.first; f < g.first + g.length; ++f) seq.at(f, g.marker)[k] = SplineAt(x, c, f);
    }
    report.filled.push_back({g, seq.labels[g.marker], ""});
  }
  return report;
}

}  // namespace facestudy::mocap
