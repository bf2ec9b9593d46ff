#include "analysis/stats/bayes_factor.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <limits>

namespace facestudy::stats {

namespace {

constexpr double kPi = 3.14159265358979323846;

// log of Rouder et al.'s integrand over g, times the Jacobian g of u = log g, without the
// constant denominator: -1/2 log(1 + n g r^2) - (nu + 1)/2 log(1 + t^2 / ((1 + n g r^2) nu))
// - 1/2 log(2 pi) - 3/2 log g - 1 / (2 g) + log g.
double LogIntegrandU(double u, double t, double n, double r) {
  const double g = std::exp(u), nu = n - 1, a = 1 + n * g * r * r;
  return -0.5 * std::log(a) - 0.5 * (nu + 1) * std::log1p(t * t / (a * nu)) -
         0.5 * std::log(2 * kPi) - 0.5 * u - 0.5 / g;
}

// The range of u = log g where the integrand is above e^-50 of its largest value, and
// that value.
struct URange {
  double lo, hi, hmax;
};

URange RangeOf(double t, double n, double r) {
  double umax = 0, hmax = -std::numeric_limits<double>::infinity();
  for (double u = -30; u <= 40; u += 0.05) {
    const double h = LogIntegrandU(u, t, n, r);
    if (h > hmax) hmax = h, umax = u;
  }
  double lo = umax, hi = umax;
  while (lo > -60 && LogIntegrandU(lo, t, n, r) > hmax - 50) lo -= 0.5;
  while (hi < 80 && LogIntegrandU(hi, t, n, r) > hmax - 50) hi += 0.5;
  return {lo, hi, hmax};
}

template <class F>
double Integrate(F f, const URange& u) {
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, u.lo, u.hi, 15, 1e-12);
}

// P(delta > 0 | t, g) under the alternative. Given g, delta ~ N(0, g r^2); with z = t s
// (s = sample sd / sigma), P(delta > 0 | z, g) = Phi(z c), c = sqrt(n g r^2 / a), and s^2
// given t and g is Gamma((nu + 1) / 2, rate (nu + t^2 / a) / 2), so that the expectation
// over s is the Student t CDF with n degrees of freedom at
// lambda = t c sqrt(n / (nu + t^2 / a)).
double PositiveGivenG(double u, double t, double n, double r, int sign) {
  const double g = std::exp(u), nu = n - 1, a = 1 + n * g * r * r;
  const double lambda = t * std::sqrt(n * g * r * r / a) * std::sqrt(n / (nu + t * t / a));
  // In double precision: Boost's default promotes to long double, at several times the
  // cost, inside an integrand evaluated some thousand times per Bayes factor.
  using Double = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
  return boost::math::cdf(boost::math::students_t_distribution<double, Double>(n), sign * lambda);
}

}  // namespace

JzsBayesFactor JzsOneSample(double t, int n, double r) {
  JzsBayesFactor out;
  if (!std::isfinite(t) || n < 2 || !(r > 0)) return out;
  const double nn = n, nu = nn - 1;
  const URange u = RangeOf(t, nn, r);
  auto w = [&](double x) { return std::exp(LogIntegrandU(x, t, nn, r) - u.hmax); };
  const double mass = Integrate(w, u);
  const double log_null = -0.5 * (nu + 1) * std::log1p(t * t / nu);
  out.bf10 = std::exp(u.hmax + std::log(mass) - log_null);
  // With a symmetric prior each half holds prior mass 1/2: BF+0 = BF10 * 2 P(delta > 0 | t).
  for (int sign : {+1, -1}) {
    const double p =
        Integrate([&](double x) { return w(x) * PositiveGivenG(x, t, nn, r, sign); }, u) / mass;
    (sign > 0 ? out.bf_plus0 : out.bf_minus0) = out.bf10 * 2 * std::min(1.0, p);
  }
  return out;
}

}  // namespace facestudy::stats
