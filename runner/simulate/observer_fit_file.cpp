#include "runner/simulate/observer_fit_file.h"

#include <chrono>
#include <cstdio>

#include "facestudy/common/number_text.h"
#include "runner/simulate/observer_file.h"

namespace facestudy::simulate {

namespace {

// One row of the parameter table: a name (FittedObserverParameters', at most 16 bytes) and
// two columns, as "%-16s %10s %10s".
std::string Row(const std::string& name, const std::string& start, const std::string& fitted) {
  char b[128];
  std::snprintf(b, sizeof b, "%-16s %10s %10s\n", name.c_str(), start.c_str(), fitted.c_str());
  return b;
}

// The fitted parameters of `m`, in FittedObserverParameters() order.
std::vector<double> FittedValues(const ObserverModel& m) {
  return {m.intercept,    m.speed_slope, m.duration_slope, m.mesh_slope,
          m.movies_slope, m.games_gap,   m.graphics_gap,   m.bias_sd};
}

std::string Comment(const ObserverFitSummary& s) {
  return "Fitted by `facestudy observer fit` to Curio et al. 2006 by simulated moments:\n" +
         std::to_string(s.studies) + " studies of " + std::to_string(s.participants) +
         " participants per evaluation, loss " + NumberText("%.4f", s.fit.loss_start) + " -> " +
         NumberText("%.4f", s.fit.loss) + " (" + std::to_string(s.fit.evaluations) +
         " evaluations).";
}

}  // namespace

std::string ObserverFitSummary::BriefReport() const {
  std::string r = "fitted by simulated moments: loss " + ReportNumber("%.4f", fit.loss_start) +
                  " -> " + ReportNumber("%.4f", fit.loss) + " in " +
                  std::to_string(fit.evaluations) + " evaluations of " + std::to_string(studies) +
                  " studies (" + NumberText("%.1f", seconds) + " s)\n\n" +
                  Row("parameter", "start", "fitted");
  const std::vector<double> before = FittedValues(start), after = FittedValues(fit.model);
  const std::vector<std::string>& names = FittedObserverParameters();
  for (size_t k = 0; k < names.size(); ++k)
    r += Row(names[k], ReportNumber("%.4f", before[k]), ReportNumber("%.4f", after[k]));
  return r + "\n" + report::ModelCheckText(check) + "\nwrote " + out.string() + "\n";
}

ObserverFitSummary FitObserverFile(const PaperDesignOptions& options, int evaluations,
                                   const std::filesystem::path& out,
                                   const std::function<void(int, double)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const PaperStudySimulator sim = PaperSimulator(options);
  ObserverFitSummary s;
  s.start = DesignObserverModel(options);
  ObserverFitOptions o;
  o.studies = options.studies, o.evaluations = evaluations;
  s.fit = FitObserverToPaper(sim, s.start, o, progress);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.studies = options.studies, s.participants = options.participants, s.out = out;
  WriteObserverModel(s.fit.model, out, Comment(s));
  s.check = PaperModelCheck(sim, s.fit.model, options.studies, 1, "The fitted model.");
  return s;
}

}  // namespace facestudy::simulate
