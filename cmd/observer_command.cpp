// facestudy observer: the simulated participants' model, fitted to the paper's statistics
// (fit) and checked against them (check).
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "analysis/report/model_check_report.h"
#include "facestudy/common/input_error.h"
#include "cmd/commands.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer_file.h"
#include "runner/simulate/observer_fit.h"
#include "runner/simulate/paper_moments.h"

namespace facestudy::cli {

namespace fs = std::filesystem;

report::ModelCheck PaperModelCheck(const simulate::PaperStudySimulator& sim,
                                   const simulate::ObserverModel& model, int studies,
                                   uint64_t our_seed, const std::string& model_text) {
  const std::vector<simulate::MomentRange> ranges = simulate::SimulatedRanges(sim, model, studies);
  const simulate::StudyMoments ours = sim.Study(model, our_seed);
  report::ModelCheck c;
  c.model = model_text + " " + std::to_string(studies) + " simulated studies of " +
            std::to_string(sim.participants()) + " participants and " +
            std::to_string(sim.expressions()) + " expressions (seeds 1 to " +
            std::to_string(studies) + "); this study is seed " + std::to_string(our_seed) + ".";
  c.compared = "Curio et al. 2006, 19 real observers";
  for (int k = 0; k < simulate::kPaperStatisticCount; ++k) {
    const simulate::PaperStatistic& st = simulate::PaperStatistics()[static_cast<size_t>(k)];
    const simulate::MomentRange& r = ranges[static_cast<size_t>(k)];
    c.rows.push_back({st.key, st.label, st.paper, ours[static_cast<size_t>(k)], r.low, r.median,
                      r.high, r.studies, r.inside, st.fitted});
  }
  return c;
}

namespace {

struct Args {
  std::string protocol, stimuli, observer, out;
  int participants = 19, studies = 200, evaluations = 1500;
};

simulate::PaperStudySimulator Simulator(const Args& a) {
  protocol::Protocol p = protocol::ReadProtocol(a.protocol);
  protocol::ResolvePairs(p, a.stimuli);
  return simulate::PaperStudySimulator(p, a.participants);
}

void AddDesignOptions(CLI::App* cmd, Args& a) {
  cmd->add_option("--protocol", a.protocol, "The paper's protocol (protocols/curio2006.toml)")
      ->required();
  cmd->add_option("--stimuli", a.stimuli,
                  "Stimulus set whose metrics the model uses (default: the protocol's)");
  cmd->add_option("--participants", a.participants, "Participants per simulated study")
      ->check(WholeNumber(2, 1000))
      ->capture_default_str();
  cmd->add_option("--studies", a.studies, "Simulated studies (common random numbers, seeds 1...)")
      ->check(WholeNumber(20, 100000))
      ->capture_default_str();
  cmd->add_option("--observer", a.observer,
                  "Observer TOML to start from or check (default: the built-in model)");
}

void Fit(const Args& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const simulate::PaperStudySimulator sim = Simulator(a);
  const simulate::ObserverModel start =
      a.observer.empty() ? simulate::ObserverModel{} : simulate::ReadObserverModel(a.observer);
  simulate::ObserverFitOptions o;
  o.studies = a.studies, o.evaluations = a.evaluations;
  const simulate::ObserverFit fit =
      simulate::FitObserverToPaper(sim, start, o, [](int n, double loss) {
        std::fprintf(stderr, "observer fit: %d evaluations, loss %.4f\n", n, loss);
      });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "fitted by simulated moments: loss %.4f -> %.4f in %d evaluations of %d studies "
      "(%.1f s)\n\n%-16s %10s %10s\n",
      fit.loss_start, fit.loss, fit.evaluations, a.studies, s, "parameter", "start", "fitted");
  const simulate::ObserverModel& m = fit.model;
  const double before[] = {start.intercept,    start.speed_slope,  start.duration_slope,
                           start.mesh_slope,   start.movies_slope, start.games_gap,
                           start.graphics_gap, start.bias_sd};
  const double after[] = {m.intercept,    m.speed_slope, m.duration_slope, m.mesh_slope,
                          m.movies_slope, m.games_gap,   m.graphics_gap,   m.bias_sd};
  for (size_t k = 0; k < simulate::FittedObserverParameters().size(); ++k)
    std::printf("%-16s %10.4f %10.4f\n", simulate::FittedObserverParameters()[k].c_str(), before[k],
                after[k]);
  char comment[512];
  std::snprintf(comment, sizeof comment,
                "Fitted by `facestudy observer fit` to Curio et al. 2006 by simulated moments:\n"
                "%d studies of %d participants per evaluation, loss %.4f -> %.4f (%d evaluations).",
                a.studies, a.participants, fit.loss_start, fit.loss, fit.evaluations);
  simulate::WriteObserverModel(m, a.out, comment);
  std::printf(
      "\n%s\nwrote %s\n",
      report::ModelCheckText(PaperModelCheck(sim, m, a.studies, 1, "The fitted model.")).c_str(),
      a.out.c_str());
}

}  // namespace

void AddObserverCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "observer", "The simulated participants' model: fit it to the paper's statistics, check it");
  cmd->require_subcommand(1);
  auto a = std::make_shared<Args>();
  auto* fit = cmd->add_subcommand(
      "fit", "Fit the observer model to the paper's statistics by simulated moments");
  AddDesignOptions(fit, *a);
  fit->add_option("--evaluations", a->evaluations, "Evaluations of the loss, at most")
      ->check(WholeNumber(10, 100000))
      ->capture_default_str();
  fit->add_option("--out", a->out, "Observer TOML to write")->required();
  fit->callback([a] { Fit(*a); });
  auto* check = cmd->add_subcommand(
      "check", "The paper's statistics beside the 95 % ranges of simulated studies of a model");
  AddDesignOptions(check, *a);
  check->callback([a] {
    const simulate::PaperStudySimulator sim = Simulator(*a);
    const simulate::ObserverModel m =
        a->observer.empty() ? simulate::ObserverModel{} : simulate::ReadObserverModel(a->observer);
    std::printf("%s",
                report::ModelCheckText(PaperModelCheck(sim, m, a->studies, 1,
                                                       a->observer.empty()
                                                           ? "The built-in observer model."
                                                           : "The model of " + a->observer + "."))
                    .c_str());
  });
}

}  // namespace facestudy::cli
