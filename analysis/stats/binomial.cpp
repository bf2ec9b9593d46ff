#include "analysis/stats/binomial.h"

#include <algorithm>
#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/binomial.hpp>
#include <cassert>
#include <cmath>

namespace facestudy::stats {

namespace bm = boost::math;

namespace {
// R's p.L and p.U of binom.test: the lower end at level alpha (0 at no successes) and
// the upper end (1 at all successes).
double LowerEnd(int x, int n, double alpha) {
  return x == 0 ? 0.0 : bm::quantile(bm::beta_distribution<double>(x, n - x + 1), alpha);
}
double UpperEnd(int x, int n, double alpha) {
  return x == n ? 1.0 : bm::quantile(bm::beta_distribution<double>(x + 1, n - x), 1 - alpha);
}
}  // namespace

ProportionInterval ClopperPearson(int x, int n, double confidence, Tail tail) {
  assert(0 <= x && x <= n && confidence > 0 && confidence < 1);
  if (n <= 0) return {0.0, 1.0};
  switch (tail) {
    case Tail::kGreater:
      return {LowerEnd(x, n, 1 - confidence), 1.0};
    case Tail::kLess:
      return {0.0, UpperEnd(x, n, 1 - confidence)};
    case Tail::kTwo:
      break;
  }
  const double alpha = (1 - confidence) / 2;
  return {LowerEnd(x, n, alpha), UpperEnd(x, n, alpha)};
}

double BinomialTest(int x, int n, double p0, Tail tail) {
  assert(0 <= x && x <= n && p0 > 0 && p0 < 1);
  if (n <= 0) return 1.0;
  const bm::binomial_distribution<double> dist(n, p0);
  const auto upper_from = [&](int k) {  // P(X >= k)
    return k <= 0 ? 1.0 : k > n ? 0.0 : bm::cdf(bm::complement(dist, k - 1));
  };
  switch (tail) {
    case Tail::kGreater:
      return upper_from(x);
    case Tail::kLess:
      return bm::cdf(dist, x);
    case Tail::kTwo:
      break;
  }
  // R's binom.test: the observed tail, plus the outcomes of the other side of the mode
  // that are no more likely than the observed (relative tolerance 1 + 1e-7).
  const double d = bm::pdf(dist, x) * (1 + 1e-7);
  const double m = n * p0;
  if (x == m) return 1.0;
  if (x < m) {
    int y = 0;  // outcomes at or above ceil(m) no more likely than x
    for (int i = static_cast<int>(std::ceil(m)); i <= n; ++i) y += bm::pdf(dist, i) <= d;
    return std::min(1.0, bm::cdf(dist, x) + upper_from(n - y + 1));
  }
  int y = 0;  // outcomes at or below floor(m) no more likely than x
  for (int i = 0; i <= static_cast<int>(std::floor(m)); ++i) y += bm::pdf(dist, i) <= d;
  return std::min(1.0, (y > 0 ? bm::cdf(dist, y - 1) : 0.0) + upper_from(x));
}

}  // namespace facestudy::stats
