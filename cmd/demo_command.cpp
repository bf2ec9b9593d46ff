// facestudy demo: every stage on the built-in data (runner/demo/demo.h).
#include <cstdio>

#include "cmd/commands.h"
#include "runner/demo/demo.h"

namespace facestudy::cli {

namespace {

// A step of the demo on the console: stages as "[demo   12.3 s] what", their results
// indented below them, warnings on stderr.
void PrintStep(const demo::DemoStep& step) {
  switch (step.kind) {
    case demo::DemoStep::Kind::kStage:
      std::printf("[demo %6.1f s] %s\n", step.seconds, step.text.c_str());
      std::fflush(stdout);
      break;
    case demo::DemoStep::Kind::kDetail:
      std::printf("           %s\n", step.text.c_str());
      break;
    case demo::DemoStep::Kind::kWarning:
      std::fprintf(stderr, "facestudy: warning: %s\n", step.text.c_str());
      break;
  }
}

}  // namespace

void AddDemoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "demo",
      "The whole pipeline on the built-in data: actors, stimuli, 19 simulated participants, "
      "export, analysis and the paper-versus-ours table");
  auto o = std::make_shared<demo::DemoOptions>();
  cmd->add_option("--out", o->out, "Folder to write")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the actors and the simulated participants")
      ->check(SeedNumber())
      ->capture_default_str();
  cmd->add_option("--participants", o->participants, "Simulated participants")
      ->check(WholeNumber(2, 1000))
      ->capture_default_str();
  cmd->callback([o] {
    const demo::DemoSummary s = demo::RunDemo(*o, PrintStep);
    std::printf("%s", s.BriefReport().c_str());
    PrintStep({demo::DemoStep::Kind::kStage, "done", s.seconds});
  });
}

}  // namespace facestudy::cli
