#pragma once
// The observer model checked against Curio et al. 2006 (what `facestudy observer check`
// prints and `facestudy demo` reports): the paper's statistics (paper_moments.h) beside
// the 95 % ranges of the same statistics over simulated studies of the paper's design,
// as a report::ModelCheck (analysis/report/model_check_report.h).

#include <cstdint>
#include <filesystem>
#include <string>

#include "analysis/report/model_check_report.h"
#include "runner/simulate/observer.h"
#include "runner/simulate/paper_moments.h"

namespace facestudy::simulate {

// The paper's statistics of `studies` simulated studies of `model` (seeds 1 to
// `studies`, common random numbers) beside the paper's, and the study of seed `our_seed`
// as "ours"; one row per statistic in PaperStatisticIndex order. `model_text` says in a
// sentence what was simulated; the check's `model` adds the design and the seeds.
report::ModelCheck PaperModelCheck(const PaperStudySimulator& simulator, const ObserverModel& model,
                                   int studies, uint64_t our_seed, const std::string& model_text);

// The paper's design as `facestudy observer` simulates it.
struct PaperDesignOptions {
  std::filesystem::path protocol;  // the paper's protocol (its pairs A against B)
  std::filesystem::path stimuli;   // the stimulus set whose metrics the model uses; empty:
                                   // the protocol's
  std::filesystem::path observer;  // observer TOML (observer_file.h); empty: the built-in model
  int participants = 19;           // per simulated study (2 to 1000)
  int studies = 200;               // simulated studies (20 to 100000)
};

// The simulator of options.protocol resolved against options.stimuli. Throws InputError
// for a protocol or stimulus set that cannot be read (protocol.h).
PaperStudySimulator PaperSimulator(const PaperDesignOptions& options);

// The model of options.observer (ReadObserverModel), or the built-in one.
ObserverModel DesignObserverModel(const PaperDesignOptions& options);

// PaperModelCheck of DesignObserverModel(options) over options.studies studies, "ours"
// seed 1, described as "The built-in observer model." or "The model of <observer>.".
report::ModelCheck CheckObserverModel(const PaperDesignOptions& options);

}  // namespace facestudy::simulate
