#include <cstdio>

#include "runner/cli/commands.h"
#include "stimuli/actors/dataset.h"

namespace facestudy::cli {

void AddActorsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "actors",
      "Write the built-in data set: the virtual scan actor (OBJ folder) and mocap actor "
      "(C3D recordings) with ground truth");
  auto out = std::make_shared<std::string>("results/actors");
  auto opts = std::make_shared<actors::ActorDatasetOptions>();
  cmd->add_option("--out", *out, "Folder to write (replaced if it exists)")->capture_default_str();
  cmd->add_option("--seed", opts->seed, "Random seed (noise, dropouts, head poses, texture)")
      ->capture_default_str();
  cmd->add_flag("--quiet", opts->quiet, "No progress output");
  cmd->callback([out, opts] {
    const auto sum = actors::WriteActorDataset(*out, *opts);
    std::printf("wrote %s\n%s\n", out->c_str(), sum.BriefReport().c_str());
  });
}

}  // namespace facestudy::cli
