#include "runner/simulate/observer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "facestudy/common/random.h"
#include "facestudy/common/version.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "runner/schedule/schedule.h"
#include "runner/session/stored_session.h"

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

std::map<std::string, std::string> ObserverAnswers(const Observer& o) {
  return {{"gender", o.male ? "male" : "female"},
          {"age", std::to_string(o.age)},
          {"exp_games", std::to_string(o.games)},
          {"exp_graphics", std::to_string(o.graphics)},
          {"exp_facial_animation", std::to_string(o.facial)},
          {"exp_animated_movies", std::to_string(o.movies)}};
}

std::string SimulatedAnswer(const protocol::QuestionnaireItem& item, const Observer& o) {
  const std::map<std::string, std::string> answers = ObserverAnswers(o);
  const auto it = answers.find(item.id);
  return it == answers.end() ? std::string() : it->second;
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
                           uint64_t seed, const ObserverModel& m) {
  const std::vector<ItemZ> z = StandardisedMetrics(p);
  std::map<std::string, ItemZ> z_of;
  for (size_t k = 0; k < p.pairs.size(); ++k) z_of[p.pairs[k].expression] = z[k];
  SimulationSummary sum;
  double chose = 0;
  for (int i = 1; i <= n; ++i) {
    const std::string id = SimulatedParticipantId(i, n);
    // A finished participant is skipped; an interrupted one continues.
    if (!session::Admit(session::StoredParticipant(store, id), {/*resume=*/true, /*again=*/false})
             .admitted())
      continue;
    const Observer o = DrawObserver(m, seed, i);
    store.SavePlan(id, schedule::MakeSchedule(p, id));
    const long long session =
        store.StartSession(id, {"simulated", "none (data-only)", "simulated", kVersion, 0});
    session::Session core = session::StoredSession(store, id, session::SessionRules::Of(p));
    for (session::Step step = core.StepAfterAnswers();
         step.kind == session::StepKind::kTrial || step.kind == session::StepKind::kBlockBreak;
         step = core.current()) {
      const schedule::PlannedTrial tr = core.trial(step.trial);
      const double pa = PreferFirst(m, o, tr.condition_a, tr.condition_b, z_of[tr.expression]);
      const SimulatedResponse r = DrawResponseFrom(m, o, pa, tr.a_left, seed, i, tr.index);
      const bool a = r.left == tr.a_left;
      const session::AnswerOutcome out =
          core.Answer({tr.index, tr.expression, tr.a_left, r.left, {}});
      store::TrialRecord rec{id,     tr.expression, tr.block, tr.index, tr.a_left,
                             r.left, a ? 1 : 0,     r.rt_s,   0,        0};
      rec.repeat_of = out.repeat_of;
      store.RecordTrial(session, rec, out.repeat);
      chose += a, ++sum.trials;
    }
    store.SaveAnswers(id, ObserverAnswers(o));
    if (!core.Finish()) throw std::logic_error("simulate: trials remain unanswered at the end");
    store.Finish(id, session);
    ++sum.participants;
  }
  sum.mean_preference = sum.trials ? chose / sum.trials : 0;
  sum.study = store.path();
  return sum;
}

std::string SimulationSummary::BriefReport() const {
  char share[64];
  std::snprintf(share, sizeof share, "%.3f", mean_preference);
  return "SIMULATED participants (not real data): " + std::to_string(participants) + " new, " +
         std::to_string(trials) + " trials, mean preference for A " + share + "\nstudy: " + study;
}

}  // namespace facestudy::simulate
