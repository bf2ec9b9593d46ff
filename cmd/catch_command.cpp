// facestudy catch: the movies of a protocol's catch trials, made in its stimulus set.
#include <cstdio>
#include <memory>

#include "cmd/commands.h"
#include "runner/catch_movies/catch_movies.h"

namespace facestudy::cli {

void AddCatchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "catch",
      "Make the movies of a protocol's catch trials in its stimulus set (clips frozen on "
      "their first frame), recorded in manifest.json; run, serve and simulate --visual make "
      "them too");
  auto o = std::make_shared<catch_movies::CatchMoviesOptions>();
  cmd->add_option("--protocol", o->protocol, "Protocol TOML")->required();
  cmd->add_option("--stimuli", o->stimuli, "Stimulus set (default: the protocol's)");
  cmd->add_flag("--quiet", o->quiet, "No progress output");
  cmd->callback(
      [o] { std::printf("%s\n", catch_movies::MakeCatchMovies(*o).BriefReport().c_str()); });
}

}  // namespace facestudy::cli
