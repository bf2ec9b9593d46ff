// Benchmark of the full study analysis (the analysis issue's figure): 19 participants x
// 72 trials (12 expressions x 6 blocks), every statistic including the mixed model, and
// the report (JSON, Markdown, HTML, CSV tables, Figure 6 as SVG and PNG). Medians of
// repeated runs; the reference beside it is the same analysis without the mixed model.
// Then a design of four conditions (issue 25's figure: 200 participants x 6 pairs x 12
// items x 4 blocks, with the ranking's Bradley-Terry fit and 1,000 bootstrap draws and
// the mixed model of the first pair), beside the paper's two-condition analysis; and issue
// 34's: 200 participants x 6 pairs x 12 items x 2 blocks x 2 questions with a declared plan
// of two exclusion rules (target 400 ms).
//
//   build/release/bench/analysis_bench [repeats]

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "analysis/report/study_report.h"
#include "analysis/study/study_analysis.h"
#include "facestudy/common/random.h"

using namespace facestudy;
using Clock = std::chrono::steady_clock;

namespace {

// 200 participants x 6 pairs of 4 conditions x 12 items x 4 blocks (57,600 trials).
study::StudyTables FourConditions() {
  Random gen(7);
  const char* c[4] = {"ours", "A", "B", "C"};
  const double worth[4] = {0.6, 0.2, 0, -0.5};
  study::StudyTables t;
  t.conditions = {"ours", "A", "B", "C"};
  for (int p = 0; p < 200; ++p) {
    int k = 0;
    for (int b = 0; b < 4; ++b)
      for (int e = 0; e < 12; ++e)
        for (int i = 0; i < 4; ++i)
          for (int j = i + 1; j < 4; ++j) {
            study::Trial tr;
            tr.participant = "P" + std::to_string(p + 100);
            tr.expression = "E" + std::to_string(e + 1);
            tr.block = b + 1, tr.trial = ++k;
            tr.condition_a = c[i], tr.condition_b = c[j];
            tr.a_left = (b + e + i) % 2 == 0;
            tr.chose_a = gen.Uniform() < 1 / (1 + std::exp(worth[j] - worth[i]));
            tr.response_left = tr.a_left == static_cast<bool>(tr.chose_a);
            tr.rt_s = 1;
            t.trials.push_back(tr);
          }
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 21;
  Random gen(1);
  study::StudyTables t;
  for (int p = 0; p < 19; ++p) {
    int k = 0;
    for (int b = 0; b < 6; ++b)
      for (int e = 0; e < 12; ++e) {
        study::Trial tr;
        tr.participant = "P" + std::to_string(p + 1);
        tr.expression = "E" + std::to_string(e + 1);
        tr.block = b + 1, tr.trial = ++k;
        tr.a_left = (b + e) % 2 == 0;
        tr.chose_a = gen.Uniform() < 0.4 + 0.03 * e;
        tr.response_left = tr.a_left == static_cast<bool>(tr.chose_a);
        t.trials.push_back(tr);
      }
    study::ParticipantInfo info;
    info.participant = "P" + std::to_string(p + 1);
    info.answers = {{"gender", p % 2 ? "female" : "male"}};
    for (const char* item :
         {"exp_games", "exp_graphics", "exp_facial_animation", "exp_animated_movies"})
      info.answers.push_back({item, std::to_string(1 + static_cast<int>(gen.Uniform() * 5))});
    t.participants.push_back(info);
  }
  for (int e = 0; e < 12; ++e)
    t.metrics.push_back({"E" + std::to_string(e + 1), 2.0 + e * 0.4, 10.0 + 5 * e, 0.5});
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("facestudy_abench_" + std::to_string(::getpid()));
  std::vector<double> full, stats_only, no_glmm, rank_only;
  for (int r = 0; r < repeats; ++r) {
    auto t0 = Clock::now();
    const study::StudyResults res = study::AnalyzeStudy(t);
    stats_only.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    report::WriteStudyReport(res, dir);
    full.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    study::StudyAnalysisOptions o;
    o.mixed_model = false;
    t0 = Clock::now();
    study::AnalyzeStudy(t, o);
    no_glmm.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    t0 = Clock::now();
    study::RankConditions(t.trials);
    rank_only.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::filesystem::remove_all(dir);
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("study analysis of 19 x 72 trials, %d repeats (medians)\n", repeats);
  std::printf("  %-50s %8.1f ms\n", "statistics + mixed model + report (all files)", median(full));
  std::printf("  %-50s %8.1f ms\n", "statistics + mixed model", median(stats_only));
  std::printf("  %-50s %8.1f ms\n", "statistics without the mixed model", median(no_glmm));
  std::printf("  %-50s %8.1f ms\n", "of them the ranking (1,000 bootstrap draws)",
              median(rank_only));
  const study::StudyTables four = FourConditions();
  std::vector<double> n_cond, n_cond_no_glmm, ranking;
  for (int r = 0; r < std::max(3, repeats / 4); ++r) {
    auto t0 = Clock::now();
    study::AnalyzeStudy(four);
    n_cond.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    study::StudyAnalysisOptions o;
    o.mixed_model = false;
    t0 = Clock::now();
    study::AnalyzeStudy(four, o);
    n_cond_no_glmm.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    t0 = Clock::now();
    study::RankConditions(four.trials, {}, four.conditions);
    ranking.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::printf("four conditions: 200 participants x 6 pairs x 12 items x 4 blocks = %zu trials\n",
              four.trials.size());
  std::printf("  %-50s %8.1f ms (target 300)\n", "all: ranking + paper's analysis + mixed model",
              median(n_cond));
  std::printf("  %-50s %8.1f ms\n", "the same without the mixed model", median(n_cond_no_glmm));
  std::printf("  %-50s %8.1f ms\n", "ranking alone (Bradley-Terry, 1,000 draws)", median(ranking));
  // Issue 34's figure: 200 participants x 6 pairs of 4 conditions x 12 items x 2 blocks x
  // 2 questions (the first two blocks of the trials above, each trial answered again for a
  // second question), with a declared plan of two exclusion rules applied first, two
  // tails, Holm over the pairs, and each question's pairs and ranking.
  study::StudyTables planned;
  planned.conditions = four.conditions;
  planned.plan.declared = true, planned.plan.study_name = "bench";
  planned.plan.questions = {{"lipsync", "Which has better lip sync?"},
                            {"realism", "Which looks more realistic?"}};
  planned.plan.exclusions = {{"median_rt_below", 0.6, 0}, {"one_side_above", 0.9, 0}};
  Random second(11);
  for (const study::Trial& x : four.trials) {
    if (x.block > 2) continue;
    study::Trial a = x, b = x;
    a.question = "lipsync", b.question = "realism";
    b.chose_a = second.Uniform() < 0.5 + (x.chose_a ? 0.1 : -0.1);
    b.response_left = b.a_left == static_cast<bool>(b.chose_a);
    planned.trials.push_back(a), planned.trials.push_back(b);
  }
  for (size_t i = 0; i < planned.trials.size(); i += 50) planned.trials[i].rt_s = 0.3;
  std::vector<double> with_rules;
  for (int r = 0; r < std::max(3, repeats / 4); ++r) {
    const auto t0 = Clock::now();
    study::AnalyzeStudy(planned);
    with_rules.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::printf(
      "issue 34: 200 participants x 6 pairs x 12 items x 2 blocks x 2 questions = %zu "
      "answers\n",
      planned.trials.size());
  std::printf("  %-50s %8.1f ms (target 400; beside: the 4-block study above %.1f ms)\n",
              "2 exclusion rules + both questions + mixed model", median(with_rules),
              median(n_cond));
  return 0;
}
