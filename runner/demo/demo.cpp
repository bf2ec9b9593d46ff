#include "runner/demo/demo.h"

#include <chrono>

#include "analysis/report/study_report.h"
#include "analysis/study/study_analysis.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "facestudy/protocols.h"
#include "runner/export/analysis_tables.h"
#include "runner/export/study_export.h"
#include "runner/present/presenter.h"
#include "runner/present/simulated_session.h"
#include "runner/present/virtual_display.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"
#include "runner/simulate/paper_model_check.h"
#include "runner/store/record_study.h"
#include "runner/store/study_store.h"
#include "stimuli/actors/dataset.h"
#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::demo {

namespace fs = std::filesystem;

namespace {

// What the stages say, timed from the demo's start.
class Steps {
 public:
  Steps(const std::function<void(const DemoStep&)>& progress, DemoSummary& summary)
      : progress_(progress), summary_(summary), t0_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  void Say(DemoStep::Kind kind, const std::string& text) const {
    if (kind == DemoStep::Kind::kWarning) summary_.warnings.push_back(text);
    if (progress_) progress_({kind, text, seconds()});
  }
  void Stage(const std::string& text) const { Say(DemoStep::Kind::kStage, text); }
  void Detail(const std::string& text) const { Say(DemoStep::Kind::kDetail, text); }
  void Warning(const std::string& text) const { Say(DemoStep::Kind::kWarning, text); }

 private:
  const std::function<void(const DemoStep&)>& progress_;
  DemoSummary& summary_;
  std::chrono::steady_clock::time_point t0_;
};

// A shipped protocol written into the demo folder, read and resolved against its stimuli.
protocol::Protocol ShippedProtocol(const fs::path& root, const char* file, const char* text) {
  WriteFileAtomically(root / file, text);
  protocol::Protocol p = protocol::ReadProtocol(root / file);
  protocol::ResolvePairs(p, root / "stimuli");
  return p;
}

// Stages 1 and 2: the built-in actors and their stimulus set under `root`.
void WriteStimuli(const fs::path& root, uint64_t seed, const Steps& steps) {
  steps.Stage("1/6 writing the built-in actors");
  actors::ActorDatasetOptions ao;
  ao.seed = seed;
  ao.quiet = true;
  actors::WriteActorDataset(root / "actors", ao);
  steps.Stage("2/6 building the stimulus set (24 movies)");
  stimulus_set::StimulusSetOptions so = stimulus_set::ActorsStimulusOptions(root / "actors");
  so.quiet = true;
  const stimulus_set::StimulusSetSummary ss = stimulus_set::BuildStimulusSet(so, root / "stimuli");
  for (const std::string& w : ss.warnings) steps.Warning(w);
  steps.Detail(ss.BriefReport());
}

// One simulated participant of quick.toml in the real window: on the display in DISPLAY,
// else on an Xvfb started for it, else skipped with a note.
void RunVisualSession(const fs::path& root, const Steps& steps) {
  const present::VirtualDisplay display;
  if (!display.note().empty()) steps.Detail(display.note());
  if (!display.available()) return;
  try {
    const protocol::Protocol q = ShippedProtocol(root, "quick.toml", kQuickToml);
    fs::remove_all(root / "visual_study");
    store::StudyStore vs(root / "visual_study");
    vs.SetStudyValue("name", q.name);
    const present::SessionSummary r =
        present::RunSession(q, vs, present::SimulatedSessionOptions(q, "V01", 1, 1));
    for (const auto& w : r.warnings) steps.Warning(w);
    steps.Detail(std::to_string(r.trials) + " trials in the window, " +
                 std::to_string(r.dropped_refreshes) + " dropped refreshes, timing " +
                 r.timing_mode + "; " + (root / "visual_study" / "study.sqlite").string());
  } catch (const InputError& e) {
    steps.Detail(std::string("skipped: ") + e.what());
  }
}

// Stages 3 to 6 on the stimulus set under `root`: the simulated study, the visual
// session, the export, the analysis and its report.
void RunStudy(const fs::path& root, const DemoOptions& options, const Steps& steps,
              DemoSummary& summary) {
  steps.Stage("3/6 running SIMULATED participants through protocols/curio2006.toml (data-only)");
  const protocol::Protocol p = ShippedProtocol(root, "curio2006.toml", kCurio2006Toml);
  fs::remove_all(root / "study");
  store::StudyStore st(root / "study");
  st.SetStudyValue("name", p.name);
  st.SetStudyValue("stimuli", fs::absolute(root / "stimuli").string());
  store::RecordDesign(st, p);  // what the export describes
  const simulate::SimulationSummary sim =
      simulate::Simulate(p, st, options.participants, options.seed);
  summary.participants = sim.participants, summary.trials = sim.trials;
  steps.Detail(std::to_string(sim.participants) + " simulated participants, " +
               std::to_string(sim.trials) + " trials (these are not real observers)");
  steps.Stage("4/6 one SIMULATED visual session of protocols/quick.toml in a real window");
  RunVisualSession(root, steps);
  steps.Stage("5/6 exporting");
  exporting::ExportStudy(st, root / "export");
  steps.Stage("6/6 analysing");
  const study::StudyResults r = study::AnalyzeStudy(exporting::AnalysisTables(st));
  // The observer model against the paper: 200 simulated studies of the same design.
  const report::ModelCheck check =
      simulate::PaperModelCheck(simulate::PaperStudySimulator(p, options.participants),
                                simulate::ObserverModel{}, 200, options.seed,
                                "The built-in observer model, fitted to the paper by "
                                "simulated moments (`facestudy observer fit`, docs/observer.md).");
  report::WriteStudyReport(r, root, &check);
  st.SetStudyValue("stimuli", fs::absolute(options.out / "stimuli").string());
  summary.paper_table = report::PaperTable(r);
  summary.model_check = report::ModelCheckText(check);
}

}  // namespace

std::string DemoSummary::BriefReport() const {
  return "\nThe participants are SIMULATED (observer model of runner/simulate/observer.h); the "
         "paper's\nvalues come from 19 real observers.\n\n" +
         paper_table +
         "\nThe observer model beside the paper: 200 simulated studies of this design "
         "(docs/observer.md)\n\n" +
         model_check + "\nreport: " + (out / "report.html").string() + "\n";
}

DemoSummary RunDemo(const DemoOptions& options,
                    const std::function<void(const DemoStep&)>& progress) {
  if (options.participants < 2 || options.participants > 1000)
    throw InputError(OptionField("participants"), 0, "must be 2 to 1000");
  DemoSummary summary;
  summary.out = options.out;
  const Steps steps(progress, summary);
  AtomicFolder folder(options.out, "report.html");  // whole, or not at all
  WriteStimuli(folder.staging(), options.seed, steps);
  RunStudy(folder.staging(), options, steps, summary);
  folder.Commit();
  summary.seconds = steps.seconds();
  return summary;
}

}  // namespace facestudy::demo
