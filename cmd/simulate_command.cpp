// facestudy simulate: simulated participants through a protocol's real schedule and store.
#include <cstdio>
#include <string>
#include <vector>

#include "cmd/commands.h"
#include "facestudy/common/input_error.h"
#include "runner/catch_movies/catch_movies.h"
#include "runner/present/simulated_session.h"
#include "runner/protocol/protocol.h"
#include "runner/protocol/rating_reader.h"
#include "runner/simulate/observer.h"
#include "runner/store/opened_study.h"
#include "runner/store/record_study.h"
#include "runner/store/study_store.h"

namespace facestudy::cli {

namespace {

struct SimulateArgs {
  std::string protocol, stimuli, study, timing_policy, observer;
  present::WindowSimulationOptions o;  // participants, seed, model, full_rt, realtime
  bool visual = false;
  std::vector<std::string> worths, qualities;
  double inattentive = 0;  // the fraction of participants answering at random and fast
};

void AddSimulateFlags(CLI::App* cmd, SimulateArgs& a) {
  cmd->add_option("--protocol", a.protocol, "Protocol TOML")->required();
  cmd->add_option("--stimuli", a.stimuli, "Stimulus set folder (default: the protocol's)");
  cmd->add_option("--study", a.study, "Study folder (study.sqlite is created there)")->required();
  cmd->add_option("--participants", a.o.participants, "Number of simulated participants")
      ->check(WholeNumber(1, kMaxSimulatedParticipants))
      ->capture_default_str();
  cmd->add_option("--seed", a.o.seed, "Seed of the observers")
      ->check(SeedNumber())
      ->capture_default_str();
  AddObserverOptions(cmd, a.o.model, a.observer, true);
  cmd->add_option("--worth", a.worths,
                  "NAME=LOGODDS, repeatable: a condition's worth for designs of other conditions "
                  "than A against B (the Bradley-Terry observer; 0 for a condition not named); "
                  "QUESTION:NAME=LOGODDS for one question of several");
  cmd->add_option("--quality", a.qualities,
                  "NAME=Q, repeatable: a rated condition's quality for a rating design, a "
                  "fraction 0 to 1 of the scale (0.75: a mean of 4 on 1-5, 75 on 0-100); "
                  "QUESTION:NAME=Q for one question of several");
  auto* visual = cmd->add_flag("--visual", a.visual,
                               "Drive the real window and its key handling (needs a display or "
                               "Xvfb)");
  cmd->add_option("--inattentive", a.inattentive,
                  "Fraction 0 to 1 of the participants (chosen by the seed) who answer at random "
                  "and fast, to test a protocol's [exclusion] rules")
      ->check(FiniteNumber() & CLI::Range(0.0, 1.0))
      ->excludes(visual)
      ->capture_default_str();
  cmd->add_flag("--realtime", a.o.realtime,
                "With --visual: real-time priority for the presenter (SCHED_FIFO; root or "
                "CAP_SYS_NICE)");
  cmd->add_option("--timing-policy", a.o.timing_policy,
                  "With --visual: vsync or paced-ok, in place of the protocol's [timing] policy")
      ->check(CLI::IsMember({"vsync", "paced-ok"}));
  cmd->add_flag("--full-rt", a.o.full_rt,
                "With --visual: answer after the observer model's reaction times (about 1.7 s), "
                "not after 0.15-0.4 s");
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "simulate",
      "Run simulated participants (a seeded observer model) through a protocol's real schedule "
      "and store (data-only)");
  auto a = std::make_shared<SimulateArgs>();
  AddSimulateFlags(cmd, *a);
  cmd->callback([a, cmd] {
    protocol::Protocol p = protocol::ReadProtocol(a->protocol);
    if (a->visual) protocol::RequireChoiceDesign(p, "facestudy simulate --visual");
    protocol::ResolvePairs(p, a->stimuli);
    if (p.design.ratings() ? !a->worths.empty() : !a->qualities.empty())
      throw InputError(p.design.ratings() ? "--worth" : "--quality", 0,
                       p.design.ratings() ? "worths are for choices; this design rates its "
                                            "clips: give each condition's quality"
                                          : "qualities are for rating designs; this design "
                                            "asks for choices: give each condition's worth");
    a->o.model = simulate::WithWorths(a->worths, p, a->o.model);
    a->o.model = ObserverFromOptions(*cmd, a->observer, a->o.model);
    store::OpenedStudy opened(a->study);
    store::StudyStore& s = opened.store();
    RecordStudy(s, p);
    s.SetStudyValue("simulation_seed", std::to_string(a->o.seed));
    if (a->visual) {  // the window shows the catch trials' movies: made first
      for (const auto& n : catch_movies::MakeCatchMovies(p).Notes())
        std::fprintf(stderr, "facestudy: %s\n", n.c_str());
      const present::WindowSimulationSummary r = present::SimulateInWindow(p, s, a->o);
      for (const auto& w : r.warnings) std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
      std::printf("%s\n", r.BriefReport().c_str());
      return;
    }
    if (p.design.ratings()) {
      const simulate::RaterModel rater = simulate::WithQualities(a->qualities, p, a->o.model.rater);
      std::printf("%s\n", simulate::SimulateRatings(p, s, a->o.participants, a->o.seed, rater,
                                                    a->o.model, a->inattentive)
                              .BriefReport()
                              .c_str());
      return;
    }
    const simulate::SimulationSummary r =
        simulate::Simulate(p, s, a->o.participants, a->o.seed, a->o.model, a->inattentive);
    std::printf("%s\n", r.BriefReport().c_str());
  });
}

}  // namespace facestudy::cli
