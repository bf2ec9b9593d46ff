#include "analysis/stats/subject_model.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace facestudy::stats {

namespace {

// The parameter vector: psi (J), delta (I), a = log nu (I). The biases'
// sum is held at 0 by a penalty kPenalty/2 (sum delta)^2 on the log-likelihood, which
// makes the Hessian regular and, at the optimum, the covariance the constrained one's
// (to within 1 / kPenalty on the sum's variance).
constexpr double kPenalty = 1e6;

struct Layout {
  int I, J;
  int psi(int j) const { return j; }
  int delta(int i) const { return J + i; }
  int a(int i) const { return J + I + i; }
  int size() const { return J + 2 * I; }
};

// The penalised log-likelihood at t, and (when asked) its gradient and Hessian. Each
// rating touches three parameters: its stimulus's psi, its observer's delta and a.
double LogLikelihood(const std::vector<SubjectRating>& data, const Layout& L,
                     const Eigen::VectorXd& t, Eigen::VectorXd* g, Eigen::MatrixXd* h) {
  if (g) g->setZero(L.size());
  if (h) h->setZero(L.size(), L.size());
  double ll = 0;
  for (const SubjectRating& x : data) {
    const int p[3] = {L.psi(x.stimulus), L.delta(x.observer), L.a(x.observer)};
    const double v = std::exp(2 * t(p[2]));  // nu^2
    const double r = x.value - t(p[0]) - t(p[1]);
    ll += -0.5 * std::log(2 * M_PI * v) - r * r / (2 * v);
    if (!g) continue;
    // d/dmu = r / v (mu = psi + delta); d/da = -1 + r^2 / v (v = e^2a).
    const double l_mu = r / v, l_a = -1 + r * r / v;
    (*g)(p[0]) += l_mu, (*g)(p[1]) += l_mu, (*g)(p[2]) += l_a;
    if (!h) continue;
    const double l_mumu = -1 / v, l_mua = -2 * r / v, l_aa = -2 * r * r / v;
    for (int k = 0; k < 2; ++k) {
      for (int m = 0; m < 2; ++m) (*h)(p[k], p[m]) += l_mumu;
      (*h)(p[k], p[2]) += l_mua, (*h)(p[2], p[k]) += l_mua;
    }
    (*h)(p[2], p[2]) += l_aa;
  }
  double sum = 0;
  for (int i = 0; i < L.I; ++i) sum += t(L.delta(i));
  ll -= 0.5 * kPenalty * sum * sum;
  if (g)
    for (int i = 0; i < L.I; ++i) (*g)(L.delta(i)) -= kPenalty * sum;
  if (h) h->block(L.delta(0), L.delta(0), L.I, L.I).array() -= kPenalty;
  return ll;
}

void Check(const std::vector<SubjectRating>& data, int I, int J) {
  if (I < 2) throw std::invalid_argument("the subject model needs at least 2 observers");
  std::vector<int> per_observer(static_cast<size_t>(I)), per_stimulus(static_cast<size_t>(J));
  for (const SubjectRating& x : data) {
    if (x.observer < 0 || x.observer >= I || x.stimulus < 0 || x.stimulus >= J ||
        !std::isfinite(x.value))
      throw std::invalid_argument("a rating's observer or stimulus is out of range");
    ++per_observer[static_cast<size_t>(x.observer)],
        ++per_stimulus[static_cast<size_t>(x.stimulus)];
  }
  for (int n : per_observer)
    if (n < 2) throw std::invalid_argument("an observer with fewer than 2 ratings");
  for (int n : per_stimulus)
    if (n < 1) throw std::invalid_argument("a stimulus without a rating");
}

// Starting values: psi the stimulus means, delta each observer's mean deviation from them,
// nu each observer's residual sd.
Eigen::VectorXd Start(const std::vector<SubjectRating>& data, const Layout& L) {
  Eigen::VectorXd t = Eigen::VectorXd::Zero(L.size());
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(L.J), n = Eigen::VectorXd::Zero(L.J);
  for (const SubjectRating& x : data) sum(x.stimulus) += x.value, n(x.stimulus) += 1;
  for (int j = 0; j < L.J; ++j) t(L.psi(j)) = sum(j) / n(j);
  Eigen::VectorXd dev = Eigen::VectorXd::Zero(L.I), m = Eigen::VectorXd::Zero(L.I);
  for (const SubjectRating& x : data) {
    const double r = x.value - t(L.psi(x.stimulus));
    dev(x.observer) += r, m(x.observer) += 1;
  }
  const double mean_dev = (dev.array() / m.array()).mean();
  for (int i = 0; i < L.I; ++i) t(L.delta(i)) = dev(i) / m(i) - mean_dev;
  Eigen::VectorXd ss_i = Eigen::VectorXd::Zero(L.I);
  for (const SubjectRating& x : data) {
    const double r = x.value - t(L.psi(x.stimulus)) - t(L.delta(x.observer));
    ss_i(x.observer) += r * r;
  }
  for (int i = 0; i < L.I; ++i) t(L.a(i)) = 0.5 * std::log(std::max(ss_i(i) / m(i), 1e-6));
  return t;
}

// One round of alternating projection (see FitSubjectModel) on t, in place.
void AlternatingStep(const std::vector<SubjectRating>& data, const Layout& L, Eigen::VectorXd& t) {
  Eigen::VectorXd num = Eigen::VectorXd::Zero(L.J), den = Eigen::VectorXd::Zero(L.J);
  for (const SubjectRating& x : data) {
    const double w = std::exp(-2 * t(L.a(x.observer)));
    num(x.stimulus) += w * (x.value - t(L.delta(x.observer))), den(x.stimulus) += w;
  }
  for (int j = 0; j < L.J; ++j) t(L.psi(j)) = num(j) / den(j);
  Eigen::VectorXd dev = Eigen::VectorXd::Zero(L.I), n = Eigen::VectorXd::Zero(L.I);
  for (const SubjectRating& x : data)
    dev(x.observer) += x.value - t(L.psi(x.stimulus)), n(x.observer) += 1;
  const double centre = (dev.array() / n.array()).mean();
  for (int i = 0; i < L.I; ++i) t(L.delta(i)) = dev(i) / n(i) - centre;
  for (int j = 0; j < L.J; ++j) t(L.psi(j)) += centre;  // the same fit, the biases summing to 0
  Eigen::VectorXd ss = Eigen::VectorXd::Zero(L.I);
  for (const SubjectRating& x : data) {
    const double r = x.value - t(L.psi(x.stimulus)) - t(L.delta(x.observer));
    ss(x.observer) += r * r;
  }
  for (int i = 0; i < L.I; ++i) t(L.a(i)) = 0.5 * std::log(std::max(ss(i) / n(i), 1e-300));
}

Estimate Symmetric(double value, double se) {
  return {value, se, value - 1.959963984540054 * se, value + 1.959963984540054 * se};
}

Estimate OnLogScale(double log_value, double se) {
  const double z = 1.959963984540054;
  return {std::exp(log_value), std::exp(log_value) * se, std::exp(log_value - z * se),
          std::exp(log_value + z * se)};
}

}  // namespace

SubjectModelFit FitSubjectModel(const std::vector<SubjectRating>& data, int observers,
                                int stimuli) {
  Check(data, observers, stimuli);
  const Layout L{observers, stimuli};
  Eigen::VectorXd t = Start(data, L), g;
  Eigen::MatrixXd h;
  SubjectModelFit fit;
  double mean = 0, var = 0;
  for (const SubjectRating& x : data) mean += x.value;
  mean /= static_cast<double>(data.size());
  for (const SubjectRating& x : data) var += (x.value - mean) * (x.value - mean);
  const double spread = std::max(std::sqrt(var / static_cast<double>(data.size())), 1e-6);
  double ll = LogLikelihood(data, L, t, &g, &h);
  // Alternating projection (Li et al. 2020's solver): each block of parameters at its
  // maximum given the others, until nothing moves: qualities the bias-free ratings'
  // inconsistency-weighted means, biases each observer's mean residual (centred), each
  // nu the observer's residual rms. It climbs to the maximum near the start; Newton's
  // method, for all its speed, can follow the likelihood to where it grows without bound
  // (one observer's nu going to 0 as the qualities fit their ratings exactly).
  for (fit.iterations = 1; fit.iterations <= 2000; ++fit.iterations) {
    const Eigen::VectorXd before = t;
    AlternatingStep(data, L, t);
    if ((t - before).cwiseAbs().maxCoeff() < 1e-10) {
      fit.converged = true;
      break;
    }
  }
  ll = LogLikelihood(data, L, t, &g, &h);
  for (int i = 0; i < L.I; ++i)  // not at the degenerate edge: no nu a thousandth of the spread
    fit.converged &= std::exp(t(L.a(i))) > 1e-3 * spread;
  const Eigen::MatrixXd cov = (-h).inverse();
  fit.log_likelihood = ll;
  for (int j = 0; j < L.J; ++j)
    fit.quality.push_back(Symmetric(t(L.psi(j)), std::sqrt(cov(L.psi(j), L.psi(j)))));
  for (int i = 0; i < L.I; ++i) {
    fit.bias.push_back(Symmetric(t(L.delta(i)), std::sqrt(cov(L.delta(i), L.delta(i)))));
    fit.inconsistency.push_back(OnLogScale(t(L.a(i)), std::sqrt(cov(L.a(i), L.a(i)))));
  }
  return fit;
}

}  // namespace facestudy::stats
