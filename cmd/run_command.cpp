// facestudy run: a participant's session in the window, into the study's store.
#include <cstdio>
#include <string>

#include "cmd/commands.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "runner/catch_movies/catch_movies.h"
#include "runner/present/presenter.h"
#include "runner/present/simulated_session.h"
#include "runner/present/study_session.h"
#include "runner/protocol/protocol.h"
#include "runner/protocol/rating_reader.h"

namespace facestudy::cli {

namespace {

struct RunArgs {
  std::string protocol, stimuli, study, participant;
  std::string timing_policy;
  bool resume = false, strict = false, again = false, visual_simulated = false, realtime = false,
       photodiode = false;
  int monitor = 0;
  uint64_t seed = 1;
};

// --strict and --timing-policy as SessionOptions::timing_policy: --strict is "vsync",
// else the flag's, else the protocol's `policy`.
std::string TimingPolicyFlags(const RunArgs& a, const std::string& policy) {
  if (a.strict && a.timing_policy == "paced-ok")
    throw InputError("--strict", 0, "contradicts --timing-policy paced-ok");
  if (a.strict) return "vsync";
  return a.timing_policy.empty() ? policy : a.timing_policy;
}

present::SessionOptions RunOptions(const RunArgs& a, const protocol::Protocol& p) {
  const std::string policy = TimingPolicyFlags(a, p.timing_policy);
  present::SessionOptions o = a.visual_simulated
                                  ? present::SimulatedSessionOptions(p, a.participant, a.seed, 1)
                                  : present::SessionOptions{};
  o.participant = a.participant;
  o.timing_policy = policy;
  o.realtime = a.realtime;
  o.monitor = a.monitor;
  o.resume = a.resume;
  o.allow_finished = a.again;
  return o;
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run", "Run a participant's 2AFC session in a window (vsync-locked, or paced without vsync)");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("--protocol", a->protocol, "Protocol TOML")->required();
  cmd->add_option("--participant", a->participant, "Participant id")->required();
  cmd->add_option("--study", a->study, "Study folder (study.sqlite)")->required();
  cmd->add_option("--stimuli", a->stimuli, "Stimulus set (default: the protocol's)");
  cmd->add_flag("--resume", a->resume,
                "Continue an interrupted session at its first unanswered trial");
  cmd->add_flag("--strict", a->strict,
                "Refuse to run without real vsync (the same as --timing-policy vsync)");
  cmd->add_option("--timing-policy", a->timing_policy,
                  "vsync or paced-ok, in place of the protocol's [timing] policy")
      ->check(CLI::IsMember({"vsync", "paced-ok"}));
  cmd->add_flag("--again", a->again, "Allow a participant who already finished");
  cmd->add_flag("--simulated", a->visual_simulated,
                "A simulated participant presses the keys (for tests and demos)");
  cmd->add_option("--monitor", a->monitor,
                  "Monitor for a full-screen protocol and for visual-angle sizing, counted from 0 "
                  "(0: the primary)")
      ->capture_default_str();
  cmd->add_flag("--realtime", a->realtime,
                "Real-time priority for the presenter (SCHED_FIFO, as Psychtoolbox's Priority; "
                "needs root or CAP_SYS_NICE), recorded with the session");
  cmd->add_option("--seed", a->seed, "Seed of the simulated participant")
      ->check(SeedNumber())
      ->capture_default_str();
  cmd->add_flag("--photodiode", a->photodiode,
                "A patch in the top-left corner, white on even and black on odd movie frames of "
                "the left clip, for a photodiode (docs/timing.md); as [display] photodiode");
  cmd->callback([a] {
    CheckId(a->participant, "participant id", "--participant");
    protocol::Protocol p = protocol::ReadProtocol(a->protocol);
    protocol::RequireWindowDesign(p);
    p.photodiode = p.photodiode || a->photodiode;
    protocol::ResolvePairs(p, a->stimuli);
    for (const auto& n : catch_movies::MakeCatchMovies(p).Notes())
      std::fprintf(stderr, "facestudy: %s\n", n.c_str());
    const present::SessionSummary r = present::RunStudySession(p, a->study, RunOptions(*a, p));
    for (const auto& w : r.warnings) std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
    std::printf("%s\n", r.BriefReport().c_str());
  });
}

}  // namespace facestudy::cli
