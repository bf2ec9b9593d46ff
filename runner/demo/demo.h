#pragma once
// The demo: every stage of facestudy on the built-in data, in one folder. The built-in
// actors, their stimulus set (24 movies), SIMULATED participants of the shipped
// protocols/curio2006.toml (data only), one SIMULATED visual session of
// protocols/quick.toml in a real window (on DISPLAY, else an Xvfb, else skipped with a
// note), the study's BIDS export, the analysis and its report, and the observer model
// beside the paper (200 simulated studies of the same design).
//
// The folder is built under a temporary name and renamed at the end: a demo that fails
// half-way leaves nothing, and an earlier demo stays until the new one is whole.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace facestudy::demo {

struct DemoOptions {
  std::filesystem::path out = "results/demo";  // the folder to write (replaced when whole)
  uint64_t seed = 1;                           // of the actors and of the simulated participants
  int participants = 19;  // simulated participants of curio2006.toml, 2 to 1000
};

// One thing the demo has to say while it runs, for the console.
struct DemoStep {
  enum class Kind {
    kStage,    // a stage begins: "1/6 writing the built-in actors", ...
    kDetail,   // what the stage just did: "24 movies ...", "19 simulated participants ..."
    kWarning,  // a warning of a stage (the stimulus set's, the visual session's)
  };
  Kind kind = Kind::kStage;
  std::string text;    // one line, no line break
  double seconds = 0;  // since RunDemo began (wall clock)
};

struct DemoSummary {
  std::filesystem::path out;          // the folder written (DemoOptions::out)
  int participants = 0, trials = 0;   // of the simulated data-only study
  std::vector<std::string> warnings;  // every kWarning step's text, in order
  double seconds = 0;                 // the whole run, wall clock
  // The paper's table beside this run's, and the observer model beside the paper, as
  // text (report::PaperTable and report::ModelCheckText).
  std::string paper_table, model_check;
  // "\nThe participants are SIMULATED ...\n\n<paper_table>\nThe observer model beside
  // the paper: ...\n\n<model_check>\nreport: <out>/report.html\n"
  std::string BriefReport() const;
};

// Writes the demo to options.out (the stages above), telling `progress` (when set) of
// each stage as it begins, of each stage's result and of each warning. Throws InputError
// for options.participants outside 2 to 1000 (naming the field `participants`) before
// anything is written, and the stages' errors, with nothing left at options.out then.
DemoSummary RunDemo(const DemoOptions& options,
                    const std::function<void(const DemoStep&)>& progress = {});

}  // namespace facestudy::demo
