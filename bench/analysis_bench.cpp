// Benchmark of the full study analysis (the analysis issue's figure): 19 participants x
// 72 trials (12 expressions x 6 blocks), every statistic including the mixed model, and
// the report (JSON, Markdown, HTML, CSV tables, Figure 6 as SVG and PNG). Medians of
// repeated runs; the reference beside it is the same analysis without the mixed model.
//
//   build/release/bench/analysis_bench [repeats]

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "analysis/report/study_report.h"
#include "analysis/study/study_analysis.h"
#include "facestudy/common/random.h"

using namespace facestudy;
using Clock = std::chrono::steady_clock;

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
    info.gender = p % 2 ? "female" : "male";
    for (double& x : info.experience) x = 1 + static_cast<int>(gen.Uniform() * 5);
    t.participants.push_back(info);
  }
  for (int e = 0; e < 12; ++e)
    t.metrics.push_back({"E" + std::to_string(e + 1), 2.0 + e * 0.4, 10.0 + 5 * e, 0.5});
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("facestudy_abench_" + std::to_string(::getpid()));
  std::vector<double> full, stats_only, no_glmm;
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
  return 0;
}
