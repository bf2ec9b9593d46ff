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

// P participants x E expressions x B blocks; P(choose A) = pa[e]; sides alternate by block.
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
    info.gender = p % 2 ? "female" : "male";
    info.age = 25;
    for (int j = 0; j < 4; ++j)
      info.experience[j] = j == 0 ? 3.0 : 1 + (p * (j + 1)) % 5;  // exp_games constant
    t.participants.push_back(info);
  }
  for (int e = 0; e < E; ++e)
    t.metrics.push_back({"E" + std::to_string(e), 2.0 + e, 10.0 * e, 0.5});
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
