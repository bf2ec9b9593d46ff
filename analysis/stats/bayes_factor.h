#pragma once
// JZS Bayes factors for the one-sample (or paired) t test: Rouder, Speckman, Sun, Morey &
// Iverson 2009, with a Cauchy prior of scale r on the standardised effect delta and
// Jeffreys' prior on the variance, as R's BayesFactor::ttestBF and JASP compute them.
// BF10 compares "delta != 0" with "delta = 0"; the directional BF+0 compares "delta > 0"
// (a half-Cauchy prior) with "delta = 0", the Bayes factor beside a one-tailed p.

#include <cmath>

namespace facestudy::stats {

inline constexpr double kJzsMediumScale = 0.70710678118654752;  // sqrt(2) / 2, "medium"

struct JzsBayesFactor {
  double bf10 = NAN;       // delta != 0 against delta = 0
  double bf_plus0 = NAN;   // delta > 0 against delta = 0
  double bf_minus0 = NAN;  // delta < 0 against delta = 0
};

// Inputs: the t statistic of a one-sample t test (finite), n >= 2 observations (df = n -
// 1), and the prior's scale r > 0 (on delta, unitless). Every factor is NaN for a t that
// is not finite or n < 2. BF10 is the one-dimensional integral over g (Rouder et al.'s
// eq. 1), evaluated on the log scale, so that it stays finite up to about 1e300; the
// directional factors split it by the posterior mass of delta > 0, from the noncentral t
// likelihood integrated over the Cauchy prior (adaptive Gauss-Kronrod in both).
JzsBayesFactor JzsOneSample(double t, int n, double r = kJzsMediumScale);

}  // namespace facestudy::stats
