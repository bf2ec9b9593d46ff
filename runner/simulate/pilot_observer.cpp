#include "runner/simulate/pilot_observer.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "facestudy/common/input_error.h"

namespace facestudy::simulate {

namespace {

int IndexOf(std::vector<std::string>& v, const std::string& s) {
  auto it = std::find(v.begin(), v.end(), s);
  if (it != v.end()) return static_cast<int>(it - v.begin());
  v.push_back(s);
  return static_cast<int>(v.size()) - 1;
}

// side_sd by the method of moments. Without a side bias participant i presses left on
// trial t with q_t = P(the left clip's condition preferred), from the fitted worths; the
// variance of the participants' shares of left presses beyond the binomial one
// (sum_t q_t (1 - q_t) / n_i^2), divided by the square of the share's slope in the logit,
// mean_t q_t (1 - q_t), is side_sd^2 to first order.
double SideSpread(const std::vector<stats::ItemComparison>& comparisons,
                  const std::vector<bool>& left_shown_a, const std::vector<bool>& pressed_left,
                  const Eigen::VectorXd& worth, int participants) {
  std::vector<double> left(participants, 0), n(participants, 0), binomial(participants, 0);
  double slope = 0;
  for (size_t t = 0; t < comparisons.size(); ++t) {
    const stats::ItemComparison& c = comparisons[t];
    const double pa = 1 / (1 + std::exp(-(worth[c.condition_a] - worth[c.condition_b])));
    const double q = left_shown_a[t] ? pa : 1 - pa;
    left[c.participant] += pressed_left[t], n[c.participant] += 1;
    binomial[c.participant] += q * (1 - q);
    slope += q * (1 - q) / static_cast<double>(comparisons.size());
  }
  double mean = 0, var = 0, expected = 0;
  for (int i = 0; i < participants; ++i) mean += left[i] / n[i] / participants;
  for (int i = 0; i < participants; ++i)
    var += std::pow(left[i] / n[i] - mean, 2) / (participants - 1),
        expected += binomial[i] / (n[i] * n[i]) / participants;
  return slope > 0 ? std::sqrt(std::max(0.0, var - expected)) / slope : 0.0;
}

}  // namespace

PilotObserverFit FitPilotObserver(const std::vector<formats::Trial>& pilot,
                                  const protocol::Protocol& p, const std::string& file) {
  PilotObserverFit fit;
  for (const auto& [a, b] : p.condition_pairs)
    IndexOf(fit.conditions, a), IndexOf(fit.conditions, b);
  std::vector<std::string> people, items;
  std::vector<stats::ItemComparison> comparisons;
  std::set<std::pair<std::string, std::string>> seen;
  std::vector<bool> left_shown_a, pressed_left;
  for (const formats::Trial& t : pilot) {
    const bool in_design =
        std::any_of(p.condition_pairs.begin(), p.condition_pairs.end(), [&](const auto& q) {
          return (q.first == t.condition_a && q.second == t.condition_b) ||
                 (q.first == t.condition_b && q.second == t.condition_a);
        });
    if (!in_design) continue;
    seen.insert(std::minmax(t.condition_a, t.condition_b));
    stats::ItemComparison c;
    c.participant = IndexOf(people, t.participant), c.item = IndexOf(items, t.expression);
    c.condition_a = IndexOf(fit.conditions, t.condition_a);
    c.condition_b = IndexOf(fit.conditions, t.condition_b);
    c.chose_a = t.chose_a != 0;
    comparisons.push_back(c);
    left_shown_a.push_back(t.a_left), pressed_left.push_back(t.response_left);
  }
  if (people.size() < 2)
    throw InputError(file, 0,
                     "holds " + std::to_string(people.size()) +
                         " participant(s) in the design's pairs: a pilot needs at least 2 to "
                         "say how much they differ");
  for (const auto& [a, b] : p.condition_pairs)
    if (!seen.count(std::minmax(a, b)))
      throw InputError(file, 0,
                       "has no trial of " + a + " against " + b + ", a pair of " + p.file.string() +
                           "'s design: the pilot must show every pair it compares");
  fit.participants = static_cast<int>(people.size());
  fit.trials = static_cast<int>(comparisons.size());
  fit.glmm = stats::BradleyTerryGlmm(fit.conditions, fit.participants,
                                     static_cast<int>(items.size()), comparisons);
  for (size_t k = 0; k < fit.conditions.size(); ++k)
    fit.model.worth[fit.conditions[k]] = fit.glmm.log_worth[static_cast<Eigen::Index>(k)];
  fit.model.bias_sd = fit.glmm.sd_participant;
  fit.model.lapse = 0;  // inside the worths already
  if (p.condition_pairs == std::vector<std::pair<std::string, std::string>>{{"A", "B"}}) {
    fit.model.intercept = fit.model.worth.at("A") - fit.model.worth.at("B");
    fit.model.speed_slope = fit.model.duration_slope = fit.model.mesh_slope = 0;
    fit.model.movies_slope = 0;
  }
  fit.model.side_sd =
      SideSpread(comparisons, left_shown_a, pressed_left, fit.glmm.log_worth, fit.participants);
  return fit;
}

PilotModel ObserverPowerModel(const ObserverModel& m, const protocol::Protocol& p) {
  PilotModel out;
  out.condition_pairs = p.condition_pairs;
  for (const auto& pair : p.pairs)
    if (std::find(out.items.begin(), out.items.end(), pair.expression) == out.items.end())
      out.items.push_back(pair.expression);
  auto worth = [&](const std::string& c) { return m.worth.count(c) ? m.worth.at(c) : 0.0; };
  out.logit.resize(static_cast<Eigen::Index>(out.items.size()),
                   static_cast<Eigen::Index>(out.condition_pairs.size()));
  for (size_t k = 0; k < out.condition_pairs.size(); ++k)
    out.logit.col(static_cast<Eigen::Index>(k))
        .setConstant(worth(out.condition_pairs[k].first) - worth(out.condition_pairs[k].second));
  out.participant_sd = m.bias_sd;
  out.lapse = m.lapse;
  return out;
}

}  // namespace facestudy::simulate
