#include "stimuli/mocap/lowpass.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"

namespace facestudy::mocap {

std::vector<Biquad> ButterworthLowpass(int order, double cutoff_hz, double rate_hz) {
  // Analogue prototype poles in conjugate pairs: s = exp(i theta_k), theta_k =
  // pi/2 + pi (2k + 1) / (2 order); each pair gives 1 / (s^2 + 2 sin(phi_k) s + 1) with
  // phi_k = pi (2k + 1) / (2 order), scaled to the pre-warped cutoff and mapped by the
  // bilinear transform s = 2 rate (1 - z^-1) / (1 + z^-1).
  const double k = std::tan(M_PI * cutoff_hz / rate_hz);  // pre-warped cutoff / (2 rate)
  std::vector<Biquad> sections;
  for (int i = 0; i < order / 2; ++i) {
    const double q2 = 2.0 * std::sin(M_PI * (2 * i + 1) / (2.0 * order));  // 1/Q
    const double norm = 1.0 / (1.0 + q2 * k + k * k);
    Biquad s;
    s.b0 = k * k * norm;
    s.b1 = 2 * s.b0;
    s.b2 = s.b0;
    s.a1 = 2 * (k * k - 1) * norm;
    s.a2 = (1 - q2 * k + k * k) * norm;
    sections.push_back(s);
  }
  return sections;
}

namespace {

// One pass of the cascade over x, starting in the steady state for x[0].
void Pass(const std::vector<Biquad>& sections, std::vector<double>& x) {
  for (const Biquad& s : sections) {
    const double c = x.front();
    double z1 = (1 - s.b0) * c, z2 = (s.b2 - s.a2) * c;
    for (double& v : x) {
      const double y = s.b0 * v + z1;
      z1 = s.b1 * v - s.a1 * y + z2;
      z2 = s.b2 * v - s.a2 * y;
      v = y;
    }
  }
}

}  // namespace

void FilterForwardBackward(const std::vector<Biquad>& sections, std::vector<double>& x) {
  const int n = static_cast<int>(x.size());
  if (n < 2 || sections.empty()) return;
  // Odd reflection about each end: 2 x[0] - x[k], as long as the filter's memory.
  const int pad = std::min(n - 1, 3 * (2 * static_cast<int>(sections.size()) + 1) * 4);
  std::vector<double> y;
  y.reserve(static_cast<size_t>(n + 2 * pad));
  for (int k = pad; k >= 1; --k) y.push_back(2 * x[0] - x[static_cast<size_t>(k)]);
  y.insert(y.end(), x.begin(), x.end());
  for (int k = 1; k <= pad; ++k)
    y.push_back(2 * x[static_cast<size_t>(n - 1)] - x[static_cast<size_t>(n - 1 - k)]);
  Pass(sections, y);
  std::reverse(y.begin(), y.end());
  Pass(sections, y);
  std::reverse(y.begin(), y.end());
  std::copy(y.begin() + pad, y.begin() + pad + n, x.begin());
}

void LowpassMarkers(MarkerSequence& seq, const LowpassOptions& o) {
  if (o.cutoff_hz <= 0) return;
  if (!(o.cutoff_hz < seq.rate_hz / 2))
    throw InputError(OptionField("lowpass_hz"), 0,
                     "cutoff " + std::to_string(o.cutoff_hz) + " Hz is not below half the " +
                         std::to_string(seq.rate_hz) + " Hz sampling rate");
  if (o.order < 2 || o.order > 8 || o.order % 2 != 0)
    throw InputError(OptionField("lowpass_order"), 0, "must be 2, 4, 6 or 8");
  const auto sections = ButterworthLowpass(o.order, o.cutoff_hz, seq.rate_hz);
  std::vector<double> piece;
  for (int m = 0; m < seq.markers(); ++m)
    for (int c = 0; c < 3; ++c)
      for (int f = 0; f < seq.frames();) {
        if (seq.missing(f, m)) {
          ++f;
          continue;
        }
        const int first = f;
        piece.clear();
        for (; f < seq.frames() && !seq.missing(f, m); ++f) piece.push_back(seq.at(f, m)[c]);
        FilterForwardBackward(sections, piece);
        for (size_t k = 0; k < piece.size(); ++k)
          seq.at(first + static_cast<int>(k), m)[c] = piece[k];
      }
}

}  // namespace facestudy::mocap
