// SimulateRatings (rater.h): simulated raters through a rating design's real schedule,
// session and store; apart from rater.cpp, the model itself.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "runner/schedule/schedule.h"
#include "runner/simulate/inattentive.h"
#include "runner/simulate/observer.h"
#include "runner/simulate/rater.h"
#include "runner/simulate/simulated_sessions.h"

namespace facestudy::simulate {

namespace {

struct Means {
  std::vector<std::string> questions, conditions;
  std::vector<std::vector<double>> sum, n;  // Q x C
  void Add(size_t q, const std::string& c, double v) {
    auto at = std::find(conditions.begin(), conditions.end(), c);
    size_t k = static_cast<size_t>(at - conditions.begin());
    if (at == conditions.end()) {
      conditions.push_back(c);
      for (size_t i = 0; i < questions.size(); ++i) sum[i].push_back(0), n[i].push_back(0);
    }
    sum[q][k] += v, n[q][k] += 1;
  }
};

// The ratings of planned trial `tr` by `rater` (participant `id`, `index`), question by
// question and, in a MUSHRA trial, clip by clip in the order shown.
std::vector<store::RatingRecord> RateTrial(const protocol::Protocol& p, const RaterModel& m,
                                           const Rater& rater, const schedule::PlannedTrial& tr,
                                           const std::string& id, int index, uint64_t seed,
                                           bool at_random) {
  Random rng(seed * 1000003ull + static_cast<uint64_t>(index) * 7919ull +
             static_cast<uint64_t>(tr.index) * 104729ull + 0xA7E5ull);
  const protocol::Pair& pair = session::PairOf(p, tr);
  const double item = ItemOffset(m, seed, tr.expression);
  std::vector<std::string> clips{tr.condition_a};
  std::vector<int> order;
  if (p.design.mushra()) {
    order = schedule::HiddenOrder(p.seed, id, tr.index, static_cast<int>(pair.hidden.size()));
    clips.clear();
    for (int k : order) clips.push_back(pair.hidden[static_cast<size_t>(k)].first);
  }
  std::vector<store::RatingRecord> out;
  for (const protocol::Question& q : p.design.Asked())
    for (size_t k = 0; k < clips.size(); ++k) {
      store::RatingRecord r =
          DrawRating(m, rater, QualityOf(m, p, q.id, clips[k]), item, q.scale, at_random, rng);
      r.question = q.id;
      if (p.design.mushra())  // a clip of several: its condition, place, plays and share
        r.condition = clips[k], r.position = static_cast<int>(k) + 1, r.plays = 1, r.watched = 1;
      out.push_back(r);
    }
  return out;
}

}  // namespace

RatingSimulationSummary SimulateRatings(const protocol::Protocol& p, store::StudyStore& store,
                                        int n, uint64_t seed, const RaterModel& m,
                                        const ObserverModel& observer, double inattentive) {
  if (!p.design.ratings()) throw std::logic_error("SimulateRatings: not a rating design");
  CheckModelAnswers(observer, p);
  CheckQualities(m, p, observer.file);
  const std::vector<int> careless = InattentiveParticipants(n, inattentive, seed);
  if (inattentive > 0)
    store.SetStudyValue("simulated_inattentive", InattentiveIdsJson(careless, n));
  RatingSimulationSummary sum;
  Means means;
  for (const protocol::Question& q : p.design.Asked()) {
    means.questions.push_back(q.id);
    means.sum.emplace_back(), means.n.emplace_back();
  }
  auto careless_one = [&careless](int i) {
    return std::binary_search(careless.begin(), careless.end(), i);
  };
  const AnswerTrial answer = [&](int i, const std::string& id, const schedule::PlannedTrial& tr) {
    SimulatedTrial t{{tr.index, tr.expression, tr.a_left, false, {}},
                     {id, tr.expression, tr.block, tr.index, tr.a_left, false, 0, 0, 0, 0}};
    store::TrialRecord& rec = t.record;
    rec.ratings = RateTrial(p, m, DrawRater(m, seed, i), tr, id, i, seed, careless_one(i));
    rec.plays = 1, rec.watched = 1, rec.rt_s = rec.ratings.front().submit_s;
    const size_t clips = rec.ratings.size() / means.questions.size();
    for (size_t k = 0; k < rec.ratings.size(); ++k) {
      const store::RatingRecord& r = rec.ratings[k];
      t.answer.ratings.push_back(r.value);
      means.Add(k / clips, r.position > 0 ? r.condition : tr.condition_a, r.value);
    }
    ++sum.trials, sum.ratings += static_cast<int>(rec.ratings.size());
    return t;
  };
  sum.participants = RunSimulatedSessions(p, store, n, answer, [&](int i) {
    sum.inattentive += careless_one(i);
    return SimulatedAnswers(observer, p.questionnaire, DrawObserver(observer, seed, i), seed, i);
  });
  sum.questions = means.questions, sum.conditions = means.conditions;
  for (size_t q = 0; q < means.questions.size(); ++q) {
    sum.mean.emplace_back();
    for (size_t c = 0; c < means.conditions.size(); ++c)
      sum.mean[q].push_back(means.n[q][c] > 0 ? means.sum[q][c] / means.n[q][c] : NAN);
  }
  sum.study = store.path();
  return sum;
}

std::string RatingSimulationSummary::BriefReport() const {
  std::string out = "SIMULATED raters (not real data): " + std::to_string(participants) + " new";
  if (inattentive > 0)
    out += " (" + std::to_string(inattentive) + " inattentive: at random and fast)";
  out += ", " + std::to_string(trials) + " trials, " + std::to_string(ratings) + " ratings";
  char b[64];
  for (size_t q = 0; q < questions.size(); ++q) {
    out += "\nmean rating";
    if (questions.size() > 1) out += " (" + questions[q] + ")";
    const char* sep = ": ";
    for (size_t c = 0; c < conditions.size(); ++c) {
      if (std::isnan(mean[q][c])) continue;
      std::snprintf(b, sizeof b, " %.2f", mean[q][c]);
      out += sep + conditions[c] + b;
      sep = ", ";
    }
  }
  return out + "\nstudy: " + study;
}

}  // namespace facestudy::simulate
