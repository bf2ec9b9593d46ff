#include "stimuli/mocap/lowpass.h"

#include <gtest/gtest.h>

#include <cmath>

#include "facestudy/common/input_error.h"

namespace facestudy::mocap {
namespace {

std::vector<double> Sine(double hz, double rate, int n) {
  std::vector<double> x(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] = std::sin(2 * M_PI * hz * i / rate);
  return x;
}

double Rms(const std::vector<double>& x, int from, int to) {
  double s = 0;
  for (int i = from; i < to; ++i) s += x[static_cast<size_t>(i)] * x[static_cast<size_t>(i)];
  return std::sqrt(s / (to - from));
}

TEST(Lowpass, ButterworthMagnitudeKnownAnswers) {
  // Forward-backward squares the magnitude: at the cutoff |H|^2 = 1/2 (-6 dB).
  const auto s = ButterworthLowpass(2, 8.0, 120.0);
  for (const auto& [hz, expect] : {std::pair{1.0, 1.0}, {8.0, 0.5}, {30.0, 0.0}}) {
    auto x = Sine(hz, 120.0, 2400);
    FilterForwardBackward(s, x);
    EXPECT_NEAR(Rms(x, 600, 1800) / (1 / std::sqrt(2.0)), expect, hz == 30.0 ? 0.01 : 0.01) << hz;
  }
}

TEST(Lowpass, ZeroLagConstantKeptAndStepSymmetric) {
  const auto s = ButterworthLowpass(4, 6.0, 120.0);
  std::vector<double> c(50, 3.25);
  FilterForwardBackward(s, c);
  for (double v : c) EXPECT_NEAR(v, 3.25, 1e-9);
  // A step through 0.5 at its middle stays centred there: no lag.
  std::vector<double> step(241, 0.0);
  for (size_t i = 121; i < step.size(); ++i) step[i] = 1.0;
  step[120] = 0.5;
  FilterForwardBackward(s, step);
  EXPECT_NEAR(step[120], 0.5, 1e-6);
  EXPECT_NEAR(step[110] + step[130], 1.0, 1e-6);
}

TEST(Lowpass, GapsStayMissingAndBadCutoffsAreRefused) {
  MarkerSequence seq;
  seq.rate_hz = 120;
  seq.labels = {"A"};
  seq.Resize(100);
  for (int f = 0; f < 100; ++f) seq.at(f, 0) = Eigen::Vector3d(f % 2, 1, 2);
  for (int f = 40; f < 50; ++f) seq.at(f, 0).setConstant(std::nan(""));
  LowpassMarkers(seq, {8.0, 2});
  EXPECT_TRUE(seq.missing(45, 0));
  EXPECT_NEAR(seq.at(20, 0).x(), 0.5, 0.05);  // the 60 Hz alternation is gone
  EXPECT_NEAR(seq.at(70, 0).y(), 1.0, 1e-9);
  EXPECT_THROW(LowpassMarkers(seq, {60.0, 2}), InputError);
  EXPECT_THROW(LowpassMarkers(seq, {8.0, 3}), InputError);
}

}  // namespace
}  // namespace facestudy::mocap
