#include "runner/simulate/rating_power.h"

#include <algorithm>
#include <cmath>

#include "analysis/study/ratings.h"
#include "facestudy/common/progress.h"
#include "runner/simulate/rater.h"

namespace facestudy::simulate {

namespace {

// The clips a trial of `pair` rates: its condition, or a MUSHRA trial's hidden clips.
std::vector<std::string> ClipsOf(const protocol::Pair& pair) {
  if (pair.hidden.empty()) return {pair.condition_a};
  std::vector<std::string> out;
  for (const auto& h : pair.hidden) out.push_back(h.first);
  return out;
}

// The rated conditions of `p`, the base first: the design's reference where it is rated.
std::vector<std::string> BaseFirst(const protocol::Protocol& p) {
  std::vector<std::string> out;
  for (const protocol::Pair& pair : p.pairs)
    for (const std::string& c : ClipsOf(pair))
      if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  const auto ref = std::find(out.begin(), out.end(), p.design.reference);
  if (!p.design.reference.empty() && ref != out.end()) std::rotate(out.begin(), ref, ref + 1);
  return out;
}

// One simulated study of `n` raters, its ratings as `analyze --ratings` reads a table.
study::RatingsTable SimulatedStudy(const protocol::Protocol& p, const RaterModel& m, int n,
                                   uint64_t seed, const std::vector<std::string>& conditions) {
  study::RatingsTable t;
  t.conditions = conditions;
  const std::vector<protocol::Question> asked = p.design.Asked();
  for (const protocol::Question& q : asked) t.questions.push_back(q.id);
  std::vector<double> offset;
  for (const protocol::Pair& pair : p.pairs) offset.push_back(ItemOffset(m, seed, pair.expression));
  for (int i = 1; i <= n; ++i) {
    const Rater rater = DrawRater(m, seed, i);
    Random rng(seed * 1000003ull + static_cast<uint64_t>(i) * 7919ull + 0xB0A7ull);
    const std::string id = "P" + std::to_string(i);
    for (int b = 0; b < std::max(p.blocks, 1); ++b)
      for (size_t e = 0; e < p.pairs.size(); ++e)
        for (const protocol::Question& q : asked)
          for (const std::string& c : ClipsOf(p.pairs[e])) {
            const store::RatingRecord r =
                DrawRating(m, rater, QualityOf(m, p, q.id, c), offset[e], q.scale, false, rng);
            t.ratings.push_back({id, p.pairs[e].expression, c, q.id, r.value, 0});
          }
  }
  return t;
}

// Whether condition `c` (1 ..) of `model` differs from the base at `alpha`.
bool Significant(const study::RatingsModel& model, size_t c, double alpha) {
  if (!model.fitted) return false;
  if (model.linear) {  // beta[0] is the intercept; t read as normal
    const double t = model.lmm.t[static_cast<Eigen::Index>(c)];
    return std::isfinite(t) && std::erfc(std::fabs(t) / std::sqrt(2.0)) < alpha;
  }
  const double pv = model.fit.p[static_cast<Eigen::Index>(c - 1)];
  return std::isfinite(pv) && pv < alpha;
}

}  // namespace

RatingPower EstimateRatingPower(const protocol::Protocol& p, const PowerOptions& o) {
  CheckQualities(o.model.rater, p, o.model.file);
  RatingPower out;
  out.conditions = BaseFirst(p);
  for (const protocol::Question& q : p.design.Asked()) out.questions.push_back(q.id);
  const size_t tests = out.questions.size() * (out.conditions.size() - 1);
  Progress bar("power", static_cast<int>(o.participants.size()) * o.simulations);
  for (int n : o.participants) {
    RatingPowerPoint pt;
    pt.participants = n;
    pt.power.assign(tests, 0);
    for (int s = 0; s < o.simulations; ++s) {
      const uint64_t seed = o.seed * 2654435761ull + static_cast<uint64_t>(n) * 104729ull +
                            static_cast<uint64_t>(s) * 7919ull;
      const study::RatingsTable t = SimulatedStudy(p, o.model.rater, n, seed, out.conditions);
      const std::vector<study::RatingsModel> models = study::FitRatingModels(t);
      bool all = true;
      for (size_t q = 0; q < models.size(); ++q)
        for (size_t c = 1; c < out.conditions.size(); ++c) {
          const bool yes = Significant(models[q], c, o.alpha);
          pt.power[q * (out.conditions.size() - 1) + c - 1] += yes;
          all = all && yes;
        }
      pt.all_power += all;
      bar.Step(std::to_string(n) + " participants");
    }
    for (double& x : pt.power) x /= o.simulations;
    pt.all_power /= o.simulations;
    out.points.push_back(pt);
  }
  return out;
}

}  // namespace facestudy::simulate
