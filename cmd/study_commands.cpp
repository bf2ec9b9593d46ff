// facestudy simulate / export: the data side of the experiment runner.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "cmd/commands.h"
#include "runner/export/study_export.h"
#include "runner/present/presenter.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"
#include "runner/store/opened_study.h"
#include "runner/store/record_study.h"
#include "runner/store/study_store.h"

namespace facestudy::cli {

namespace fs = std::filesystem;

namespace {

// What `run` checks before it opens the window, reading the study only (when it holds
// one): the study's protocol, and the participant's earlier sessions. The study is
// written only once the display and its timing have passed.
void CheckRunStudy(const fs::path& study, const protocol::Protocol& p,
                   const std::string& participant, bool resume, bool again) {
  const fs::path db = study / "study.sqlite";
  std::error_code ec;
  if (!fs::is_regular_file(db, ec) || fs::file_size(db, ec) == 0) return;  // nothing stored yet
  const store::StudyStore s(study, store::Access::kRead);
  store::CheckStudyProtocol(s, p);
  if (!s.HasParticipant(participant)) return;
  if (s.IsFinished(participant) && !again)
    throw InputError(participant, 0, "has already finished this study (pass --again to run more)");
  if (!s.IsFinished(participant) && !s.Answers(participant).empty() && !resume)
    throw InputError(
        participant, 0,
        "has an interrupted session in " + study.string() + ": pass --resume to continue it");
}

// --worth NAME=LOGODDS values, each naming a condition of the protocol's design.
std::map<std::string, double> ParseWorths(const std::vector<std::string>& worths,
                                          const protocol::Protocol& p) {
  std::map<std::string, double> out;
  for (const std::string& w : worths) {
    const size_t eq = w.find('=');
    char* end = nullptr;
    const double v = eq == std::string::npos ? 0 : std::strtod(w.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq == 0 || !end || *end || end == w.c_str() + eq + 1 ||
        !std::isfinite(v))
      throw InputError("--worth", 0, "'" + w + "' is not NAME=LOGODDS (for example ours=0.8)");
    const std::string name = w.substr(0, eq);
    bool known = false;
    for (const auto& [c1, c2] : p.condition_pairs) known |= c1 == name || c2 == name;
    if (!known) throw InputError("--worth", 0, "'" + name + "' is no condition of the design");
    out[name] = v;
  }
  return out;
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "simulate",
      "Run simulated participants (a seeded observer model) through a protocol's real schedule "
      "and store (data-only)");
  struct Args {
    std::string protocol, stimuli, study, timing_policy, observer;
    int participants = 19;
    uint64_t seed = 1;
    bool visual = false, full_rt = false, realtime = false;
    simulate::ObserverModel model;
    std::vector<std::string> worths;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--protocol", a->protocol, "Protocol TOML")->required();
  cmd->add_option("--stimuli", a->stimuli, "Stimulus set folder (default: the protocol's)");
  cmd->add_option("--study", a->study, "Study folder (study.sqlite is created there)")->required();
  cmd->add_option("--participants", a->participants, "Number of simulated participants")
      ->check(WholeNumber(1, kMaxSimulatedParticipants))
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the observers")
      ->check(SeedNumber())
      ->capture_default_str();
  AddObserverOptions(cmd, a->model, a->observer, true);
  cmd->add_option("--worth", a->worths,
                  "NAME=LOGODDS, repeatable: a condition's worth for designs of other conditions "
                  "than A against B (the Bradley-Terry observer; 0 for a condition not named)");
  cmd->add_flag("--visual", a->visual,
                "Drive the real window and its key handling (needs a display or Xvfb)");
  cmd->add_flag("--realtime", a->realtime,
                "With --visual: real-time priority for the presenter (SCHED_FIFO; root or "
                "CAP_SYS_NICE)");
  cmd->add_option("--timing-policy", a->timing_policy,
                  "With --visual: vsync or paced-ok, in place of the protocol's [timing] policy")
      ->check(CLI::IsMember({"vsync", "paced-ok"}));
  cmd->add_flag("--full-rt", a->full_rt,
                "With --visual: answer after the observer model's reaction times (about 1.7 s), "
                "not after 0.15-0.4 s");
  cmd->callback([a, cmd] {
    if (a->participants < 1) throw InputError("--participants", 0, "must be at least 1");
    protocol::Protocol p = protocol::ReadProtocol(a->protocol);
    protocol::ResolvePairs(p, a->stimuli);
    a->model.worth = ParseWorths(a->worths, p);
    a->model = ObserverFromOptions(*cmd, a->observer, a->model);
    store::OpenedStudy opened(a->study);
    store::StudyStore& s = opened.store();
    RecordStudy(s, p);
    s.SetStudyValue("simulation_seed", std::to_string(a->seed));
    if (a->visual) {
      int trials = 0;
      for (int i = 1; i <= a->participants; ++i) {
        const std::string id = simulate::SimulatedParticipantId(i, a->participants);
        if (s.IsFinished(id)) continue;
        present::SessionOptions o = VisualAutopilot(p, id, a->seed, i, a->full_rt, a->model);
        o.realtime = a->realtime;
        o.timing_policy = a->timing_policy.empty() ? p.timing_policy : a->timing_policy;
        const present::SessionSummary r = present::RunSession(p, s, o);
        for (const auto& w : r.warnings)
          std::fprintf(stderr, "facestudy: warning: %s: %s\n", id.c_str(), w.c_str());
        trials += r.trials;
      }
      std::printf("SIMULATED participants (not real data) in the real window: %d trials\n", trials);
      return;
    }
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
      "export",
      "Export a study as a BIDS dataset: each participant's trials (sub-<id>/beh), "
      "participants.tsv, and the trial, participant and preference-score tables under "
      "derivatives/facestudy/");
  auto study = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--study", *study, "Study folder")->required();
  cmd->add_option("--out", *out, "Folder to write")->required();
  cmd->callback([study, out] {
    if (fs::is_regular_file(*study)) throw InputError(*study, 0, store::kStudyIsAFolder);
    if (!fs::exists(fs::path(*study) / "study.sqlite"))
      throw InputError(*study, 0, "has no study.sqlite");
    const store::StudyStore s(*study, store::Access::kRead);
    AtomicFolder folder(*out, "dataset_description.json");  // whole, or not at all
    const int n = exporting::ExportStudy(s, folder.staging());
    folder.Commit();
    std::printf("wrote %d files to %s\n", n, out->c_str());
  });
}

}  // namespace facestudy::cli

#include "facestudy/common/random.h"
#include "runner/present/presenter.h"
#include "runner/simulate/observer.h"

namespace facestudy::cli {

// Reaction times are short (0.15-0.4 s) for a quick run, or, with full_rt, drawn from the
// observer model's ex-Gaussian as in a data-only simulation.
present::SessionOptions VisualAutopilot(const protocol::Protocol& p, const std::string& id,
                                        uint64_t seed, int index, bool full_rt,
                                        const simulate::ObserverModel& model) {
  present::SessionOptions o;
  o.participant = id;
  const simulate::Observer obs = simulate::DrawObserver(model, seed, index);
  const std::vector<simulate::ItemZ> z = simulate::StandardisedMetrics(p);
  auto rng = std::make_shared<Random>(seed * 31 + static_cast<uint64_t>(index));
  auto trial = std::make_shared<int>(0);  // the trials shown so far, repeats included
  o.autopilot = [p, obs, z, rng, trial, model, full_rt, seed, index](
                    const std::string& kind, bool a_left, const std::string& item, double* delay) {
    *delay = 0.05;
    if (kind == "trial") {
      size_t k = 0;
      while (k < p.pairs.size() && p.pairs[k].expression != item) ++k;
      // The data-only simulation's observer: the same choice, side bias and reaction time.
      const simulate::SimulatedResponse r = simulate::DrawResponse(
          model, obs, k < z.size() ? z[k] : simulate::ItemZ{}, a_left, seed, index, ++*trial);
      *delay = full_rt ? r.rt_s : std::min(0.4, 0.15 - 0.1 * std::log(1 - rng->Uniform()));
      return r.left ? p.key_left : p.key_right;
    }
    if (kind == "question") {
      if (item == "gender") return std::string(obs.male ? "2" : "1");
      if (item == "age") return std::to_string(obs.age);
      if (item == "exp_games") return std::to_string(obs.games);
      if (item == "exp_graphics") return std::to_string(obs.graphics);
      if (item == "exp_facial_animation") return std::to_string(obs.facial);
      if (item == "exp_animated_movies") return std::to_string(obs.movies);
      return std::string("1");
    }
    return std::string("SPACE");
  };
  return o;
}

void AddRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run", "Run a participant's 2AFC session in a window (vsync-locked, or paced without vsync)");
  struct Args {
    std::string protocol, stimuli, study, participant;
    std::string timing_policy;
    bool resume = false, strict = false, again = false, visual_simulated = false, realtime = false,
         photodiode = false;
    int monitor = 0;
    uint64_t seed = 1;
  };
  auto a = std::make_shared<Args>();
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
    if (a->photodiode) p.photodiode = true;
    protocol::ResolvePairs(p, a->stimuli);
    CheckRunStudy(a->study, p, a->participant, a->resume, a->again);
    present::SessionOptions o = a->visual_simulated ? VisualAutopilot(p, a->participant, a->seed, 1)
                                                    : present::SessionOptions{};
    o.participant = a->participant;
    if (a->strict && a->timing_policy == "paced-ok")
      throw InputError("--strict", 0, "contradicts --timing-policy paced-ok");
    o.timing_policy = a->strict                  ? "vsync"
                      : a->timing_policy.empty() ? p.timing_policy
                                                 : a->timing_policy;
    o.realtime = a->realtime;
    o.monitor = a->monitor;
    o.allow_finished = a->again;
    std::optional<store::OpenedStudy> opened;  // once the display and its timing have passed
    const present::SessionSummary r = present::RunSession(
        p,
        [&]() -> store::StudyStore& {
          opened.emplace(a->study, /*keep_answers=*/true);  // a person's answers stay
          RecordStudy(opened->store(), p);
          return opened->store();
        },
        o);
    for (const auto& w : r.warnings) std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
    std::vector<double> work = r.work_ms_medians;
    std::sort(work.begin(), work.end());
    std::printf(
        "%s: %d trials recorded, %d dropped refreshes, %d trials repeated, timing %s (measured "
        "%.1f Hz, %s, %s, back buffer %s), work per refresh: median %.2f ms, max %.2f ms, "
        "%s%s\n",
        a->participant.c_str(), r.trials, r.dropped_refreshes, r.repeated_trials,
        r.timing_mode.c_str(), r.measured_refresh_hz, r.timestamp_source.c_str(),
        r.scheduling.c_str(), r.back_buffer.c_str(), work.empty() ? 0.0 : work[work.size() / 2],
        r.max_work_ms, r.driver.c_str(), r.quit_early ? ", quit early (recorded trials kept)" : "");
  });
}

}  // namespace facestudy::cli
