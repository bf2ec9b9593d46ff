#include "runner/simulate/observer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "facestudy/common/random.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "runner/schedule/schedule.h"
#include "runner/simulate/inattentive.h"
#include "runner/simulate/simulated_sessions.h"

namespace facestudy::simulate {

Observer DrawObserver(const ObserverModel& m, uint64_t seed, int index) {
  Random rng(seed * 1000003ull + static_cast<uint64_t>(index));
  Observer o;
  o.male = rng.Uniform() < 0.5;
  o.age = rng.Int(24, 35);
  auto rating = [&](double centre) {
    return std::clamp(static_cast<int>(std::lround(rng.Normal(centre, 1.0))), 1, 5);
  };
  o.games = rating(2.0 + (o.male ? m.games_gap : 0.0)),
  o.graphics = rating(2.0 + (o.male ? m.graphics_gap : 0.0));
  o.facial = rating(1.6), o.movies = rating(3.0);
  o.bias = rng.Normal(0, m.bias_sd), o.side = rng.Normal(0, m.side_sd);
  return o;
}

std::map<std::string, double> ParseWorths(const std::vector<std::string>& items,
                                          const protocol::Protocol& p) {
  const std::string field = OptionField("worth");
  std::map<std::string, double> out;
  for (const std::string& w : items) {
    const size_t eq = w.find('=');
    char* end = nullptr;
    const double v = eq == std::string::npos ? 0 : std::strtod(w.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq == 0 || !end || *end || end == w.c_str() + eq + 1 ||
        !std::isfinite(v))
      throw InputError(field, 0, "'" + w + "' is not NAME=LOGODDS (for example ours=0.8)");
    const std::string name = w.substr(0, eq);
    bool known = false;
    for (const auto& [c1, c2] : p.condition_pairs) known |= c1 == name || c2 == name;
    if (!known) throw InputError(field, 0, "'" + name + "' is no condition of the design");
    out[name] = v;
  }
  return out;
}

ObserverModel ForQuestion(const ObserverModel& m, const std::string& question) {
  const auto q = m.question_worth.find(question);
  if (q == m.question_worth.end()) return m;
  ObserverModel out = m;
  for (const auto& [c, w] : q->second) out.worth[c] = w;
  return out;
}

ObserverModel WithWorths(const std::vector<std::string>& items, const protocol::Protocol& p,
                         ObserverModel m) {
  std::vector<std::string> plain;
  for (const std::string& w : items) {
    const size_t colon = w.find(':'), eq = w.find('=');
    if (colon == std::string::npos || (eq != std::string::npos && eq < colon)) {
      plain.push_back(w);
      continue;
    }
    const std::string question = w.substr(0, colon);
    const bool known = std::any_of(p.design.questions.begin(), p.design.questions.end(),
                                   [&](const protocol::Question& q) { return q.id == question; });
    if (!known)
      throw InputError(
          OptionField("worth"),
          0, "'" + question + "' is no question of the design (its questions: " + [&] {
            std::string ids;
            for (const auto& q : p.design.questions) ids += (ids.empty() ? "" : ", ") + q.id;
            return ids;
          }() + ")");
    for (const auto& [c, v] : ParseWorths({w.substr(colon + 1)}, p))
      m.question_worth[question][c] = v;
  }
  for (const auto& [c, v] : ParseWorths(plain, p)) m.worth[c] = v;
  return m;
}

std::map<std::string, std::string> ObserverAnswers(const Observer& o) {
  return {{"gender", o.male ? "male" : "female"},
          {"age", std::to_string(o.age)},
          {"exp_games", std::to_string(o.games)},
          {"exp_graphics", std::to_string(o.graphics)},
          {"exp_facial_animation", std::to_string(o.facial)},
          {"exp_animated_movies", std::to_string(o.movies)}};
}

namespace {

// An answer drawn from `item`'s declared type with `rng` (SimulatedAnswer's fallback).
std::string DeclaredTypeAnswer(const protocol::QuestionnaireItem& item, Random& rng) {
  if (item.type == "text") return "simulated";
  if (item.type == "number") {
    const bool declared = std::isfinite(item.minimum) || std::isfinite(item.maximum);
    const double lo = std::ceil(std::max(-1e9, declared ? item.Minimum() : 18.0));
    const double hi = std::floor(std::min(1e9, declared ? item.Maximum() : 65.0));
    if (lo > hi) {  // a range without a whole number in it
      char b[32];
      std::snprintf(b, sizeof b, "%.10g", item.Minimum());
      return b;
    }
    const double v = std::min(hi, lo + std::floor(rng.Uniform() * (hi - lo + 1)));
    return std::to_string(static_cast<long long>(v));
  }
  const std::vector<std::string> choices = item.choices();
  if (choices.empty()) return "";
  return choices[std::min(
      choices.size() - 1,
      static_cast<size_t>(rng.Uniform() * static_cast<double>(choices.size())))];
}

}  // namespace

std::string SimulatedAnswer(const ObserverModel& m, const protocol::QuestionnaireItem& item,
                            const Observer& o, uint64_t seed, int index) {
  Random rng(Fnv1a(item.id) ^ (seed * 1000003ull + static_cast<uint64_t>(index) * 7919ull));
  if (const auto d = m.answers.find(item.id); d != m.answers.end())
    return DrawDistributedAnswer(d->second, item, rng);
  const std::map<std::string, std::string> model = ObserverAnswers(o);
  if (const auto it = model.find(item.id);
      it != model.end() && item.CheckAnswer(it->second).empty())
    return it->second;
  return DeclaredTypeAnswer(item, rng);
}

std::map<std::string, std::string> SimulatedAnswers(
    const ObserverModel& m, const std::vector<protocol::QuestionnaireItem>& items,
    const Observer& o, uint64_t seed, int index) {
  std::map<std::string, std::string> out;
  for (const protocol::QuestionnaireItem& item : items)
    if (std::string a = SimulatedAnswer(m, item, o, seed, index); !a.empty()) out[item.id] = a;
  return out;
}

void CheckModelAnswers(const ObserverModel& m, const protocol::Protocol& p) {
  CheckAnswerDistributions(m.answers, p.questionnaire, m.file.empty() ? "observer" : m.file);
}

double PreferA(const ObserverModel& m, const Observer& o, const ItemZ& z) {
  const double logit = m.intercept + o.bias + m.movies_slope * (o.movies - 3) +
                       m.speed_slope * z.head_speed + m.duration_slope * z.duration +
                       m.mesh_slope * z.mesh_difference;
  return m.lapse / 2 + (1 - m.lapse) / (1 + std::exp(-logit));
}

std::string SimulatedParticipantId(int index, int count) {
  char id[16];
  std::snprintf(id, sizeof id, count > 99 ? "S%03d" : "S%02d", index);
  return id;
}

double PreferFirst(const ObserverModel& m, const Observer& o, const std::string& a,
                   const std::string& b, const ItemZ& z) {
  if (a == "A" && b == "B") return PreferA(m, o, z);
  if (a == "B" && b == "A") return 1 - PreferA(m, o, z);
  auto worth = [&](const std::string& c) { return m.worth.count(c) ? m.worth.at(c) : 0.0; };
  return m.lapse / 2 + (1 - m.lapse) / (1 + std::exp(-(worth(a) - worth(b) + o.bias)));
}

double CatchRight(const ObserverModel& m) {
  return std::min(1 - m.lapse / 2, 1 - 1e-9);
}

SimulatedResponse DrawResponse(const ObserverModel& m, const Observer& o, const ItemZ& z,
                               bool a_left, uint64_t seed, int index, int trial) {
  return DrawResponseFrom(m, o, PreferA(m, o, z), a_left, seed, index, trial);
}

SimulatedResponse DrawResponseFrom(const ObserverModel& m, const Observer& o, double pa,
                                   bool a_left, uint64_t seed, int index, int trial) {
  // P(press left) from P(A) and the side of A, shifted by the side bias.
  const double pl_raw = a_left ? pa : 1 - pa;
  const double pl = 1 / (1 + std::exp(-(std::log(pl_raw / (1 - pl_raw)) + o.side)));
  Random rng(seed * 1000003ull + static_cast<uint64_t>(index) * 7919ull +
             static_cast<uint64_t>(trial) * 104729ull);
  SimulatedResponse r;
  r.left = rng.Uniform() < pl;
  const double rt = rng.Normal(m.rt_mu, m.rt_sigma) - m.rt_tau * std::log(1 - rng.Uniform());
  r.rt_s = std::max(0.2, rt);
  return r;
}

namespace {

// `value[k]` standardised over its finite values (sample SD); a missing value (NaN) and
// every value of a metric that does not vary get z = 0.
std::vector<double> Standardise(std::vector<double> value) {
  double n = 0, mean = 0, var = 0;
  for (double v : value)
    if (std::isfinite(v)) mean += v, ++n;
  mean = n > 0 ? mean / n : 0;
  for (double v : value)
    if (std::isfinite(v)) var += std::pow(v - mean, 2) / std::max(1.0, n - 1);
  const double sd = std::sqrt(var);
  for (double& v : value) v = std::isfinite(v) && sd > 0 ? (v - mean) / sd : 0.0;
  return value;
}

// The metrics of `expression`; zeros for one the pairs lack.
ItemZ ZOf(const std::map<std::string, ItemZ>& z_of, const std::string& expression) {
  const auto it = z_of.find(expression);
  return it == z_of.end() ? ItemZ{} : it->second;
}

}  // namespace

std::vector<ItemZ> StandardisedMetrics(const protocol::Protocol& p) {
  return StandardisedMetrics(p, formats::ReadStimulusManifest(p.stimuli / "manifest.json"));
}

std::vector<ItemZ> StandardisedMetrics(const protocol::Protocol& p,
                                       const formats::StimulusManifest& m) {
  const size_t n = p.pairs.size();
  std::vector<double> speed(n, NAN), duration(n, NAN), mesh(n, NAN);
  for (size_t k = 0; k < n; ++k)
    if (const formats::ManifestExpression* e = m.Find(p.pairs[k].expression))
      speed[k] = e->head_speed_mm_s, duration[k] = e->duration_s, mesh[k] = e->mesh_difference_mm;
  speed = Standardise(speed), duration = Standardise(duration), mesh = Standardise(mesh);
  std::vector<ItemZ> z(n);
  for (size_t k = 0; k < n; ++k) z[k] = {speed[k], duration[k], mesh[k]};
  return z;
}

SimulationSummary Simulate(const protocol::Protocol& p, store::StudyStore& store, int n,
                           uint64_t seed, const ObserverModel& m, double inattentive) {
  CheckModelAnswers(m, p);
  const std::vector<int> careless = InattentiveParticipants(n, inattentive, seed);
  if (inattentive > 0)
    store.SetStudyValue("simulated_inattentive", InattentiveIdsJson(careless, n));
  const std::vector<ItemZ> z = StandardisedMetrics(p);
  const std::vector<protocol::Question> questions = p.design.Asked();
  std::map<std::string, ItemZ> z_of;
  for (size_t k = 0; k < p.pairs.size(); ++k) z_of[p.pairs[k].expression] = z[k];
  SimulationSummary sum;
  double chose = 0;
  int preference_trials = 0;  // the trials of the design: catch trials left out
  auto careless_one = [&careless](int i) {
    return std::binary_search(careless.begin(), careless.end(), i);
  };
  const AnswerTrial answer = [&](int i, const std::string& id, const schedule::PlannedTrial& tr) {
    const Observer o = DrawObserver(m, seed, i);
    std::vector<SimulatedResponse> r;  // one per question, each from its own stream
    const bool catch_trial = !tr.catch_kind.empty();
    for (size_t k = 0; k < questions.size(); ++k) {
      const ObserverModel mk = ForQuestion(m, questions[k].id);
      const uint64_t sk = seed + 0x9E3779B97F4A7C15ull * k;  // k = 0: the seed itself
      // A catch trial's first condition is right: an attentive observer misses it only
      // when a lapse guesses wrong.
      const double pa = catch_trial ? CatchRight(mk)
                                    : PreferFirst(mk, o, tr.condition_a, tr.condition_b,
                                                  ZOf(z_of, tr.expression));
      r.push_back(careless_one(i) ? DrawInattentiveResponse(sk, i, tr.index)
                                  : DrawResponseFrom(mk, o, pa, tr.a_left, sk, i, tr.index));
    }
    const bool a = r[0].left == tr.a_left;
    SimulatedTrial t{
        {tr.index, tr.expression, tr.a_left, r[0].left, {}},
        {id, tr.expression, tr.block, tr.index, tr.a_left, r[0].left, a ? 1 : 0, r[0].rt_s, 0, 0}};
    for (size_t k = 1; k < r.size(); ++k) {
      t.answer.further_left.push_back(r[k].left);
      t.record.further.push_back(
          {questions[k].id, r[k].left, r[k].left == tr.a_left ? 1 : 0, r[k].rt_s});
    }
    ++sum.trials;
    if (!catch_trial) chose += a, ++preference_trials;
    return t;
  };
  sum.participants = RunSimulatedSessions(p, store, n, answer, [&](int i) {
    sum.inattentive += careless_one(i);
    return SimulatedAnswers(m, p.questionnaire, DrawObserver(m, seed, i), seed, i);
  });
  sum.mean_preference = preference_trials ? chose / preference_trials : 0;
  sum.study = store.path();
  return sum;
}

std::string SimulationSummary::BriefReport() const {
  char share[64];
  std::snprintf(share, sizeof share, "%.3f", mean_preference);
  const std::string careless =
      inattentive > 0 ? " (" + std::to_string(inattentive) + " inattentive: at random and fast)"
                      : "";
  return "SIMULATED participants (not real data): " + std::to_string(participants) + " new" +
         careless + ", " + std::to_string(trials) +
         " trials, share choosing the pair's first condition " + share + "\nstudy: " + study;
}

}  // namespace facestudy::simulate
