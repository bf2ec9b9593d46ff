// facestudy demo: every stage on the built-in data.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "analysis/report/line_plot.h"
#include "analysis/report/study_report.h"
#include "analysis/study/study_analysis.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/protocols.h"
#include "cmd/commands.h"
#include "runner/export/analysis_tables.h"
#include "runner/export/study_export.h"
#include "runner/present/presenter.h"
#include "runner/present/simulated_session.h"
#include "runner/present/virtual_display.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"
#include "runner/simulate/paper_model_check.h"
#include "runner/simulate/power.h"
#include "runner/store/record_study.h"
#include "runner/store/study_store.h"
#include "stimuli/actors/dataset.h"
#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::cli {

namespace fs = std::filesystem;

namespace {

// A shipped protocol written into the demo folder, read and resolved against its stimuli.
protocol::Protocol ShippedProtocol(const fs::path& root, const char* file, const char* text) {
  WriteFileAtomically(root / file, text);
  protocol::Protocol p = protocol::ReadProtocol(root / file);
  protocol::ResolvePairs(p, root / "stimuli");
  return p;
}

// One simulated participant of quick.toml in the real window: on the display in DISPLAY,
// else on an Xvfb started for it, else skipped with a note.
void RunVisualSession(const fs::path& root) {
  const present::VirtualDisplay display;
  if (!display.note().empty()) std::printf("           %s\n", display.note().c_str());
  if (!display.available()) return;
  try {
    const protocol::Protocol q = ShippedProtocol(root, "quick.toml", kQuickToml);
    fs::remove_all(root / "visual_study");
    store::StudyStore vs(root / "visual_study");
    vs.SetStudyValue("name", q.name);
    const present::SessionSummary r =
        present::RunSession(q, vs, present::SimulatedSessionOptions(q, "V01", 1, 1));
    for (const auto& w : r.warnings) std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
    std::printf("           %d trials in the window, %d dropped refreshes, timing %s; %s\n",
                r.trials, r.dropped_refreshes, r.timing_mode.c_str(),
                (root / "visual_study" / "study.sqlite").c_str());
  } catch (const InputError& e) {
    std::printf("           skipped: %s\n", e.what());
  }
}

}  // namespace

void AddDemoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "demo",
      "The whole pipeline on the built-in data: actors, stimuli, 19 simulated participants, "
      "export, analysis and the paper-versus-ours table");
  auto out = std::make_shared<std::string>("results/demo");
  auto seed = std::make_shared<uint64_t>(1);
  auto participants = std::make_shared<int>(19);
  cmd->add_option("--out", *out, "Folder to write")->capture_default_str();
  cmd->add_option("--seed", *seed, "Seed of the actors and the simulated participants")
      ->check(SeedNumber())
      ->capture_default_str();
  cmd->add_option("--participants", *participants, "Simulated participants")
      ->check(WholeNumber(2, 1000))
      ->capture_default_str();
  cmd->callback([out, seed, participants] {
    if (*participants < 2 || *participants > 1000)
      throw InputError("--participants", 0, "must be 2 to 1000");
    const auto t0 = std::chrono::steady_clock::now();
    auto stage = [&](const char* what) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("[demo %6.1f s] %s\n", s, what);
      std::fflush(stdout);
    };
    // Built under a temporary name and renamed at the end: a demo that fails half-way
    // leaves nothing, and an earlier demo stays until the new one is whole.
    AtomicFolder folder(*out, "report.html");
    const fs::path root = folder.staging();
    stage("1/6 writing the built-in actors");
    actors::ActorDatasetOptions ao;
    ao.seed = *seed;
    ao.quiet = true;
    actors::WriteActorDataset(root / "actors", ao);
    stage("2/6 building the stimulus set (24 movies)");
    stimulus_set::StimulusSetOptions so = stimulus_set::ActorsStimulusOptions(root / "actors");
    so.quiet = true;
    const stimulus_set::StimulusSetSummary ss =
        stimulus_set::BuildStimulusSet(so, root / "stimuli");
    for (const std::string& w : ss.warnings)
      std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
    std::printf("           %s\n", ss.BriefReport().c_str());
    stage("3/6 running SIMULATED participants through protocols/curio2006.toml (data-only)");
    const protocol::Protocol p = ShippedProtocol(root, "curio2006.toml", kCurio2006Toml);
    fs::remove_all(root / "study");
    {
      store::StudyStore st(root / "study");
      st.SetStudyValue("name", p.name);
      st.SetStudyValue("stimuli", fs::absolute(root / "stimuli").string());
      store::RecordDesign(st, p);  // what the export describes
      const simulate::SimulationSummary sim = simulate::Simulate(p, st, *participants, *seed);
      std::printf(
          "           %d simulated participants, %d trials (these are not real observers)\n",
          sim.participants, sim.trials);
      stage("4/6 one SIMULATED visual session of protocols/quick.toml in a real window");
      RunVisualSession(root);
      stage("5/6 exporting");
      exporting::ExportStudy(st, root / "export");
      stage("6/6 analysing");
      const study::StudyResults r = study::AnalyzeStudy(exporting::AnalysisTables(st));
      // The observer model against the paper: 200 simulated studies of the same design.
      const report::ModelCheck check = simulate::PaperModelCheck(
          simulate::PaperStudySimulator(p, *participants), simulate::ObserverModel{}, 200, *seed,
          "The built-in observer model (runner/simulate/observer.h), fitted to the paper by "
          "simulated moments (`facestudy observer fit`, docs/observer.md).");
      report::WriteStudyReport(r, root, &check);
      st.SetStudyValue("stimuli", fs::absolute(fs::path(*out) / "stimuli").string());
      std::printf(
          "\nThe participants are SIMULATED (observer model of runner/simulate/observer.h); the "
          "paper's\n"
          "values come from 19 real observers.\n\n%s\nThe observer model beside the paper: "
          "200 simulated studies of this design (docs/observer.md)\n\n%s\nreport: %s\n",
          report::PaperTable(r).c_str(), report::ModelCheckText(check).c_str(),
          (fs::path(*out) / "report.html").c_str());
    }
    folder.Commit();
    stage("done");
  });
}

}  // namespace facestudy::cli
