// facestudy observer: the simulated participants' model, fitted to the paper's statistics
// (fit) and checked against them (check): runner/simulate/observer_fit_file.h and
// paper_model_check.h.
#include <cstdio>
#include <memory>

#include "analysis/report/model_check_report.h"
#include "cmd/commands.h"
#include "runner/simulate/observer_fit_file.h"
#include "runner/simulate/paper_model_check.h"

namespace facestudy::cli {

namespace {

struct Args {
  simulate::PaperDesignOptions o;
  std::string out;
  int evaluations = 1500;
};

void AddDesignOptions(CLI::App* cmd, Args& a) {
  cmd->add_option("--protocol", a.o.protocol, "The paper's protocol (protocols/curio2006.toml)")
      ->required();
  cmd->add_option("--stimuli", a.o.stimuli,
                  "Stimulus set whose metrics the model uses (default: the protocol's)");
  cmd->add_option("--participants", a.o.participants, "Participants per simulated study")
      ->check(WholeNumber(2, 1000))
      ->capture_default_str();
  cmd->add_option("--studies", a.o.studies, "Simulated studies (common random numbers, seeds 1...)")
      ->check(WholeNumber(20, 100000))
      ->capture_default_str();
  cmd->add_option("--observer", a.o.observer,
                  "Observer TOML to start from or check (default: the built-in model)");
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
  fit->callback([a] {
    const auto progress = [](int n, double loss) {
      std::fprintf(stderr, "observer fit: %d evaluations, loss %.4f\n", n, loss);
    };
    std::printf(
        "%s",
        simulate::FitObserverFile(a->o, a->evaluations, a->out, progress).BriefReport().c_str());
  });
  auto* check = cmd->add_subcommand(
      "check", "The paper's statistics beside the 95 % ranges of simulated studies of a model");
  AddDesignOptions(check, *a);
  check->callback([a] {
    std::printf("%s", report::ModelCheckText(simulate::CheckObserverModel(a->o)).c_str());
  });
}

}  // namespace facestudy::cli
