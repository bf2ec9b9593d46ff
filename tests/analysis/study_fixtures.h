#pragma once
// The synthetic studies the analysis tests share: the paper's design (conditions A and B)
// with a questionnaire and the items' metrics, and a study of three conditions of a lab's
// own with known win probabilities per pair and item.

#include <string>
#include <vector>

#include "analysis/study/study_tables.h"
#include "facestudy/common/random.h"

namespace facestudy::study_fixtures {

using study::ParticipantInfo;
using study::StudyTables;
using study::Trial;

// The paper's experience items, in its questionnaire's order.
inline const char* const kExperienceColumns[4] = {"exp_games", "exp_graphics",
                                                  "exp_facial_animation", "exp_animated_movies"};

// The analysis plan of the paper's protocol (protocols/curio2006.toml): one-tailed tests
// toward A, the metrics and the questionnaire correlated, the paper's sections.
inline study::AnalysisPlan PaperPlan() {
  study::AnalysisPlan plan;
  plan.declared = true, plan.study_name = "curio2006", plan.tails = "one", plan.toward = "A";
  plan.paper = true;
  plan.correlations.emplace();
  for (const char* m : {"duration_s", "head_speed_mm_s", "mesh_difference_mm"})
    plan.correlations->push_back({m, ""});
  for (const char* e : kExperienceColumns) plan.correlations->push_back({"gender=male", e});
  for (const char* e : kExperienceColumns) plan.correlations->push_back({e, ""});
  plan.questionnaire.push_back({"gender", "Gender", "choice", {"female", "male", "other"}});
  plan.questionnaire.push_back({"age", "Age in years", "number"});
  for (const char* e : kExperienceColumns) plan.questionnaire.push_back({e, e, "scale"});
  return plan;
}

// P participants x E expressions x B blocks; P(choose A) = pa[e]; sides alternate by block;
// the paper's plan (PaperPlan) and questionnaire.
inline StudyTables Synthetic(int P, int E, int B, const std::vector<double>& pa,
                             uint64_t seed = 1) {
  Random gen(seed);
  StudyTables t;
  for (int p = 0; p < P; ++p) {
    int k = 0;
    for (int b = 0; b < B; ++b)
      for (int e = 0; e < E; ++e) {
        Trial tr;
        tr.participant = "P" + std::to_string(p);
        tr.expression = "E" + std::to_string(e);
        tr.block = b + 1, tr.trial = ++k;
        tr.a_left = (b + e + p) % 2 == 0;
        tr.chose_a = gen.Uniform() < pa[e];
        tr.response_left = tr.a_left == static_cast<bool>(tr.chose_a);
        tr.rt_s = 1.0;
        t.trials.push_back(tr);
      }
    ParticipantInfo info;
    info.participant = "P" + std::to_string(p);
    info.answers = {{"gender", p % 2 ? "female" : "male"}, {"age", "25"}};
    for (int j = 0; j < 4; ++j)  // exp_games constant
      info.answers.push_back(
          {kExperienceColumns[j], std::to_string(j == 0 ? 3 : 1 + (p * (j + 1)) % 5)});
    t.participants.push_back(info);
  }
  for (int e = 0; e < E; ++e)
    t.metrics.push_back({"E" + std::to_string(e), 2.0 + e, 10.0 * e, 0.5});
  t.plan = PaperPlan();
  return t;
}

struct TruePair {
  const char *first, *second;
  double p_first;  // over items; item e adds 0.04 (e - 1.5)
};
inline const TruePair kTrue[] = {
    {"ours", "baseline", 0.7}, {"ours", "lowres", 0.85}, {"baseline", "lowres", 0.6}};

inline double TrueProportion(const TruePair& t, int item) {
  return t.p_first + 0.04 * (item - 1.5);
}

// P participants, 4 items, every pair `reps` times per item (one block per repetition);
// half the trials name a pair the other way round (condition_a its second condition).
inline StudyTables ThreeConditions(int P, int reps, uint64_t seed) {
  Random gen(seed);
  StudyTables t;
  for (int p = 0; p < P; ++p) {
    int n = 0;
    for (int r = 0; r < reps; ++r)
      for (int e = 0; e < 4; ++e)
        for (int k = 0; k < 3; ++k) {
          Trial tr;
          tr.participant = "P" + std::to_string(p);
          tr.expression = "E" + std::to_string(e);
          tr.block = r + 1, tr.trial = ++n;
          const bool flip = (p + e + r + k) % 2 == 1;
          tr.condition_a = flip ? kTrue[k].second : kTrue[k].first;
          tr.condition_b = flip ? kTrue[k].first : kTrue[k].second;
          const bool first_won = gen.Uniform() < TrueProportion(kTrue[k], e);
          tr.chose_a = first_won != flip;
          tr.a_left = (r + e) % 2 == 0;
          tr.response_left = tr.a_left == static_cast<bool>(tr.chose_a);
          tr.rt_s = 1.0;
          t.trials.push_back(tr);
        }
  }
  return t;
}

}  // namespace facestudy::study_fixtures
