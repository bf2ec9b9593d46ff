#include <chrono>
#include <cstdio>
#include <filesystem>

#include "analysis/report/study_report.h"
#include "analysis/study/study_analysis.h"
#include "cmd/commands.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "runner/export/analysis_tables.h"

namespace facestudy::cli {

namespace {
struct AnalyzeArgs {
  exporting::AnalysisInputs in;
  std::string out = "results/analysis", ratings, reference;
  double alpha = 0.05;
  bool no_mixed = false, no_exclusions = false;
};
// Whether the table `file` holds ratings (a `rating` column, no `response`): what
// `export` writes as ratings.csv, or a lab's own table of them.
bool IsRatingsTable(const std::string& file) {
  const CsvTable t = ReadCsvTable(file);
  return t.Column("rating") >= 0 && t.Column("response") < 0;
}

}  // namespace

void AddAnalyzeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "analyze", "The paper's statistics and a report from trial tables (or a study's database)");
  auto a = std::make_shared<AnalyzeArgs>();
  CLI::Option* trials = cmd->add_option(
      "--trials", a->in.trials,
      "trials.csv: participant,expression,block,trial,a_side,response,chose_a,rt_s; or a "
      "table of ratings (participant,item,condition,rating[,question][,block]), as --ratings");
  cmd->add_option("--participants", a->in.participants,
                  "participants.csv: participant, then one column per questionnaire item");
  cmd->add_option("--protocol", a->in.protocol,
                  "Protocol TOML whose [analysis], [exclusion] and questionnaire give the plan "
                  "(default: the one the study recorded)");
  cmd->add_flag("--no-exclusions", a->no_exclusions,
                "Analyse every participant: the protocol's exclusion rules are not applied");
  cmd->add_option("--metrics", a->in.metrics,
                  "metrics.csv (expression,duration_s,head_speed_mm_s,mesh_difference_mm) or a "
                  "stimulus manifest.json");
  cmd->add_option("--study", a->in.study,
                  "A study folder with study.sqlite (written by facestudy simulate)")
      ->excludes(trials);  // one source of trials: the other would be ignored
  cmd->add_option("--ratings", a->ratings,
                  "A table of ratings (participant,item,condition,rating[,question]): mean "
                  "opinion scores with intervals and the ordinal mixed model, instead of trials")
      ->excludes(trials);
  cmd->add_option("--reference", a->reference,
                  "With --ratings: the (hidden) reference condition: each condition's difference "
                  "to it, and MUSHRA's post-screening on a 0-100 scale");
  cmd->add_option("--out", a->out,
                  "Folder for results.json, report.html, report.md, tables and figures")
      ->capture_default_str();
  cmd->add_option("--alpha", a->alpha, "Critical p value")->capture_default_str();
  cmd->add_flag("--no-mixed-model", a->no_mixed,
                "Skip the trial-level mixed-effects logistic regression");
  cmd->callback([a] {
    if (!a->ratings.empty())
      return AnalyzeRatings(a->ratings, a->reference, a->out, !a->no_exclusions);
    if (!a->in.trials.empty() && IsRatingsTable(a->in.trials))  // an export's ratings.csv
      return AnalyzeRatings(a->in.trials, a->reference, a->out, !a->no_exclusions);
    if (!a->in.study.empty())  // a rating study's answers are ratings, not choices
      if (const study::RatingsTable r = exporting::RatingsTableOf(a->in.study); !r.ratings.empty())
        return AnalyzeRatingsTable(r, a->reference, a->out, !a->no_exclusions);
    const auto start = std::chrono::steady_clock::now();
    const study::StudyTables t = exporting::AnalysisTables(a->in);
    study::StudyAnalysisOptions o;
    o.alpha = a->alpha;
    o.mixed_model = !a->no_mixed;
    o.exclusions = !a->no_exclusions;
    const study::StudyResults r = study::AnalyzeStudy(t, o);
    AtomicFolder folder(a->out, "results.json");  // whole, or not at all
    const report::ReportSummary s = report::WriteStudyReport(r, folder.staging());
    folder.Commit();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const std::string counts = study::AnalysedCountsText(
        t.trials, r.exclusion ? &*r.exclusion : nullptr, r.expressions.size(), r.blocks.size());
    std::printf("%s\n\n%s\n%s", counts.c_str(), s.headline.c_str(),
                s.paper_table.empty() ? "" : (s.paper_table + "\n").c_str());
    for (const auto& n : r.notes) std::printf("note: %s\n", n.c_str());
    std::printf("wrote %d files to %s (report.html) in %.0f ms\n", s.files, a->out.c_str(), ms);
  });
}

}  // namespace facestudy::cli
