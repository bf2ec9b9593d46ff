// facestudy simulate / export: the data side of the experiment runner.
#include <cstdio>
#include <filesystem>

#include "facestudy/common/input_error.h"
#include "runner/cli/commands.h"
#include "runner/export/study_export.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"
#include "runner/store/study_store.h"

namespace facestudy::cli {

namespace fs = std::filesystem;

void AddSimulateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "simulate",
      "Run simulated participants (a seeded observer model) through a protocol's real schedule "
      "and store (data-only)");
  struct Args {
    std::string protocol, stimuli, study;
    int participants = 19;
    uint64_t seed = 1;
    simulate::ObserverModel model;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--protocol", a->protocol, "Protocol TOML")->required();
  cmd->add_option("--stimuli", a->stimuli, "Stimulus set folder (default: the protocol's)");
  cmd->add_option("--study", a->study, "Study folder (study.sqlite is created there)")->required();
  cmd->add_option("--participants", a->participants, "Number of simulated participants")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the observers")->capture_default_str();
  cmd->add_option("--speed-slope", a->model.speed_slope,
                  "Change of the logit of preferring A per SD of head speed")
      ->capture_default_str();
  cmd->add_option("--intercept", a->model.intercept, "Logit of preferring A at average head speed")
      ->capture_default_str();
  cmd->add_option("--lapse", a->model.lapse, "Lapse rate")->capture_default_str();
  cmd->callback([a] {
    if (a->participants < 1) throw InputError("--participants", 0, "must be at least 1");
    protocol::Protocol p = protocol::ReadProtocol(a->protocol);
    protocol::ResolvePairs(p, a->stimuli);
    store::StudyStore s(a->study);
    s.SetStudyValue("name", p.name);
    s.SetStudyValue("stimuli", fs::absolute(p.stimuli).string());
    s.SetStudyValue("protocol", fs::absolute(p.file).string());
    const simulate::SimulationSummary r =
        simulate::Simulate(p, s, a->participants, a->seed, a->model);
    std::printf(
        "SIMULATED participants (not real data): %d new, %d trials, mean preference for A "
        "%.3f\nstudy: %s\n",
        r.participants, r.trials, r.mean_preference, (fs::path(a->study) / "study.sqlite").c_str());
  });
}

void AddExportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export", "Export a study's trials, participants, preference scores and BIDS-style TSV");
  auto study = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--study", *study, "Study folder")->required();
  cmd->add_option("--out", *out, "Folder to write")->required();
  cmd->callback([study, out] {
    if (!fs::exists(fs::path(*study) / "study.sqlite"))
      throw InputError(*study, 0, "has no study.sqlite");
    store::StudyStore s(*study);
    const int n = exporting::ExportStudy(s, *out);
    std::printf("wrote %d files to %s\n", n, out->c_str());
  });
}

}  // namespace facestudy::cli
