// facestudy power: the power of a design's tests by simulating whole studies
// (runner/simulate/power_study.h).
#include <cstdio>
#include <memory>

#include "cmd/commands.h"
#include "runner/simulate/power_study.h"

namespace facestudy::cli {

void AddPowerCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "power", "Power of the per-expression t tests and the ANOVA by simulating whole studies");
  struct Args {
    std::string participants = "10:40:5", out = "results/power", observer;
    simulate::PowerStudyOptions o;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--protocol", a->o.protocol, "Protocol TOML")->required();
  cmd->add_option("--stimuli", a->o.stimuli, "Stimulus set (head speeds from its manifest)");
  cmd->add_option("--participants", a->participants, "Sample sizes FROM:TO:STEP or a list")
      ->capture_default_str();
  cmd->add_option("--simulations", a->o.power.simulations,
                  "Simulated studies per sample size (a rating design's default: 200)")
      ->check(WholeNumber(1, simulate::kMaxPowerSimulations))
      ->capture_default_str();
  cmd->add_option("--seed", a->o.power.seed, "Seed")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--alpha", a->o.power.alpha, "Critical p value of the simulated tests")
      ->check(FiniteNumber())
      ->capture_default_str();
  AddObserverOptions(cmd, a->o.power.model, a->observer, false);
  cmd->add_option("--quality", a->o.qualities,
                  "NAME=Q, repeatable: a rated condition's quality for a rating design, a "
                  "fraction 0 to 1 of the scale; QUESTION:NAME=Q for one question of several");
  cmd->add_option("--pilot", a->o.pilot,
                  "A pilot's trials.csv: power of every condition pair of the protocol's design "
                  "from the pilot's preferences and their spread between participants");
  cmd->add_option("--out", a->out, "Folder for power.csv and power.png")->capture_default_str();
  cmd->callback([a, cmd] {
    a->o.power.model = ObserverFromOptions(*cmd, a->observer, a->o.power.model);
    a->o.power.participants = simulate::ParseSampleSizes(a->participants);
    a->o.simulations_chosen = cmd->count("--simulations") > 0;

    std::printf("%s", simulate::RunPowerStudy(a->o, a->out).BriefReport().c_str());
  });
}

}  // namespace facestudy::cli
