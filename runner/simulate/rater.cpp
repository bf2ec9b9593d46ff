#include "runner/simulate/rater.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"

namespace facestudy::simulate {

namespace {

// FNV-1a of `s`: an item's stream, the same whatever order items come in.
uint64_t Hash(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

bool IsAnchor(const std::string& condition) {
  return condition.rfind("anchor_", 0) == 0;
}

// The conditions `p`'s design rates: every one-clip pair's condition, every hidden clip's.
std::vector<std::string> RatedConditions(const protocol::Protocol& p) {
  std::vector<std::string> out;
  auto once = [&out](const std::string& c) {
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  };
  for (const protocol::Pair& pair : p.pairs) {
    if (pair.hidden.empty()) once(pair.condition_a);
    for (const auto& h : pair.hidden) once(h.first);
  }
  return out;
}

bool IsQuestion(const protocol::Protocol& p, const std::string& id) {
  for (const protocol::Question& q : p.design.Asked())
    if (q.id == id) return true;
  return false;
}

bool IsRated(const std::vector<std::string>& rated, const std::string& c) {
  return std::find(rated.begin(), rated.end(), c) != rated.end();
}

}  // namespace

bool RaterModel::Differs() const {
  const RaterModel d;
  return bias_sd != d.bias_sd || inconsistency != d.inconsistency ||
         inconsistency_spread != d.inconsistency_spread || item_sd != d.item_sd ||
         rt_mu != d.rt_mu || rt_sigma != d.rt_sigma || rt_tau != d.rt_tau || !quality.empty() ||
         !question_quality.empty();
}

double QualityOf(const RaterModel& m, const protocol::Protocol& p, const std::string& question,
                 const std::string& condition) {
  if (const auto q = m.question_quality.find(question); q != m.question_quality.end())
    if (const auto c = q->second.find(condition); c != q->second.end()) return c->second;
  if (const auto c = m.quality.find(condition); c != m.quality.end()) return c->second;
  if (p.design.mushra() && condition == p.design.reference) return kReferenceQuality;
  if (p.design.mushra() && IsAnchor(condition)) return kAnchorQuality;
  return kDefaultQuality;
}

RaterModel WithQualities(const std::vector<std::string>& items, const protocol::Protocol& p,
                         RaterModel m) {
  const std::string field = OptionField("quality");
  const std::vector<std::string> rated = RatedConditions(p);
  for (const std::string& item : items) {
    const size_t eq = item.find('=');
    const std::string lhs = item.substr(0, eq);
    const size_t colon = lhs.find(':');
    const std::string question = colon == std::string::npos ? "" : lhs.substr(0, colon);
    const std::string name = colon == std::string::npos ? lhs : lhs.substr(colon + 1);
    char* end = nullptr;
    const double q = eq == std::string::npos ? 0 : std::strtod(item.c_str() + eq + 1, &end);
    if (eq == std::string::npos || name.empty() || !end || *end || end == item.c_str() + eq + 1 ||
        !std::isfinite(q))
      throw InputError(field, 0, "'" + item + "' is not NAME=Q (for example ours=0.75)");
    if (q < 0 || q > 1)
      throw InputError(field, 0, "'" + item + "': a quality is a fraction of the scale, 0 to 1");
    if (!IsRated(rated, name))
      throw InputError(field, 0, "'" + name + "' is no condition the design rates");
    if (!question.empty() && !IsQuestion(p, question))
      throw InputError(field, 0, "'" + question + "' is no question of the design");
    (question.empty() ? m.quality : m.question_quality[question])[name] = q;
  }
  return m;
}

void CheckQualities(const RaterModel& m, const protocol::Protocol& p, const std::string& file) {
  const std::string where = file.empty() ? "observer" : file;
  const std::vector<std::string> rated = RatedConditions(p);
  for (const auto& [c, q] : m.quality)
    if (!IsRated(rated, c))
      throw InputError(where, 0,
                       "[rater.quality] names '" + c + "', which the design does not rate");
  for (const auto& [question, qs] : m.question_quality) {
    if (!IsQuestion(p, question))
      throw InputError(
          where, 0,
          "[rater.quality." + question + "]: the design asks no question '" + question + "'");
    for (const auto& [c, q] : qs)
      if (!IsRated(rated, c))
        throw InputError(
            where, 0,
            "[rater.quality." + question + "] names '" + c + "', which the design does not rate");
  }
}

Rater DrawRater(const RaterModel& m, uint64_t seed, int index) {
  Random rng(seed * 1000003ull + static_cast<uint64_t>(index) * 7919ull + 0x5A7E5ull);
  Rater r;
  r.bias = rng.Normal(0, m.bias_sd);
  r.inconsistency = m.inconsistency * std::exp(m.inconsistency_spread * rng.Normal());
  return r;
}

double ItemOffset(const RaterModel& m, uint64_t seed, const std::string& item) {
  Random rng(seed ^ Hash(item));
  return rng.Normal(0, m.item_sd);
}

double RatingOnScale(const protocol::Scale& scale, double u) {
  const double x = std::clamp(u, 0.0, 1.0);
  if (scale.kind == "categories") {
    const int highest = scale.lowest + scale.points - 1;
    return std::round(scale.lowest + x * (highest - scale.lowest));
  }
  // A thousandth of the range, as a slider that moves freely gives (the page's step "any"):
  // not whole points, so the analysis fits the linear model.
  const double step = (scale.max - scale.min) / 1000;
  return std::clamp(scale.min + std::round(x * 1000) * step, scale.min, scale.max);
}

store::RatingRecord DrawRating(const RaterModel& m, const Rater& rater, double q,
                               double item_offset, const protocol::Scale& scale, bool inattentive,
                               Random& rng) {
  store::RatingRecord r;
  const double noise = rng.Normal();
  const double u =
      inattentive ? rng.Uniform() : q + item_offset + rater.bias + rater.inconsistency * noise;
  r.value = RatingOnScale(scale, u);
  const double rt = inattentive
                        ? 0.8 * std::exp(rng.Normal(0, 0.3))
                        : rng.Normal(m.rt_mu, m.rt_sigma) - m.rt_tau * std::log(1 - rng.Uniform());
  r.submit_s = std::max(0.5, rt);
  r.first_move_s = r.submit_s * rng.Uniform(0.2, 0.6);
  return r;
}

}  // namespace facestudy::simulate
