#pragma once
// Exact inference on one binomial proportion, as R's binom.test computes it: the
// Clopper-Pearson interval (from Boost.Math's beta quantiles) and the exact test with
// either alternative. No normal approximation anywhere: the intervals a lab publishes for
// "ours preferred in 78 % of trials [71, 84]".

#include "analysis/stats/tests.h"

namespace facestudy::stats {

// A proportion's interval, both ends in [0, 1], low <= high.
struct ProportionInterval {
  double low = 0, high = 1;
};

// The exact (Clopper-Pearson) interval of the proportion from `successes` of `n` trials
// (0 <= successes <= n, n >= 1) at `confidence` (0 < confidence < 1, e.g. 0.95), as R's
// binom.test(successes, n, conf.level = confidence) with the alternative of `tail`:
// two-sided splits 1 - confidence between the ends; kGreater gives [low, 1] and kLess
// [0, high] with the whole of 1 - confidence in the one end. The low end is 0 at 0
// successes, the high end 1 at n. n == 0 (nothing observed) gives [0, 1].
ProportionInterval ClopperPearson(int successes, int n, double confidence = 0.95,
                                  Tail tail = Tail::kTwo);

// The exact binomial test's p value of `successes` of `n` trials (0 <= successes <= n)
// against the proportion p0 (0 < p0 < 1), as R's binom.test: kGreater P(X >= successes),
// kLess P(X <= successes), kTwo the probability of every outcome no more likely than the
// observed one (within R's relative tolerance 1 + 1e-7), at most 1. n == 0 gives 1.
double BinomialTest(int successes, int n, double p0 = 0.5, Tail tail = Tail::kTwo);

}  // namespace facestudy::stats
