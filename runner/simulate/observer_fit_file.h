#pragma once
// `facestudy observer fit`: the observer model fitted to Curio et al. 2006 by simulated
// moments (observer_fit.h), from the built-in model or an observer TOML, written as an
// observer TOML (observer_file.h) with the fit's provenance as its comment, and checked
// against the paper (paper_model_check.h).

#include <filesystem>
#include <functional>
#include <string>

#include "analysis/report/model_check_report.h"
#include "runner/simulate/observer_fit.h"
#include "runner/simulate/paper_model_check.h"

namespace facestudy::simulate {

struct ObserverFitSummary {
  ObserverModel start;        // the model the fit started from
  ObserverFit fit;            // the fitted model, its loss before and after, the evaluations
  int studies = 0;            // simulated studies per evaluation of the loss
  int participants = 0;       // per simulated study
  double seconds = 0;         // wall time of the fit, s
  report::ModelCheck check;   // the fitted model against the paper (seed 1 as "ours")
  std::filesystem::path out;  // the observer TOML written

  // The loss before and after, each fitted parameter at the start and fitted (4
  // decimals), the check (report::ModelCheckText) and the file written.
  std::string BriefReport() const;
};

// Fits options' observer model (DesignObserverModel) to the paper with options.studies
// studies of options.participants per evaluation, at most `evaluations` evaluations
// (10 to 100000), writes it to `out` atomically and checks it. `progress(evaluations,
// best loss)` as FitObserverToPaper calls it. Throws InputError as PaperSimulator and
// ReadObserverModel do, or for an `out` that cannot be written.
ObserverFitSummary FitObserverFile(const PaperDesignOptions& options, int evaluations,
                                   const std::filesystem::path& out,
                                   const std::function<void(int, double)>& progress = {});

}  // namespace facestudy::simulate
