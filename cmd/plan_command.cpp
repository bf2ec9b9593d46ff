// facestudy plan: what a protocol's design asks of each participant, before anyone runs it.
#include <cstdio>
#include <memory>

#include "cmd/commands.h"
#include "runner/protocol/protocol.h"
#include "runner/schedule/design_summary.h"

namespace facestudy::cli {

void AddPlanCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plan",
      "Print a protocol's design: conditions, pairs, trials per participant and per pair, "
      "the balance of sides and the session's length");
  struct Args {
    std::string protocol, stimuli;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--protocol", a->protocol, "Protocol TOML")->required();
  cmd->add_option("--stimuli", a->stimuli, "Stimulus set folder (default: the protocol's)");
  cmd->callback([a] {
    protocol::Protocol p = protocol::ReadProtocol(a->protocol);
    protocol::ResolvePairs(p, a->stimuli);
    std::printf("%s: %s", a->protocol.c_str(), schedule::SummarizeDesign(p).Report().c_str());
  });
}

}  // namespace facestudy::cli
