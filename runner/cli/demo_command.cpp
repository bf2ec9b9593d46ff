// facestudy power and facestudy demo.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "analysis/report/line_plot.h"
#include "analysis/report/study_report.h"
#include "analysis/study/study_analysis.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/protocols.h"
#include "runner/cli/commands.h"
#include "runner/export/study_export.h"
#include "runner/present/presenter.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"
#include "runner/simulate/power.h"
#include "runner/store/study_store.h"
#include "stimuli/actors/dataset.h"
#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::cli {

namespace fs = std::filesystem;

namespace {
constexpr int kMaxStudyParticipants = 100000;               // per simulated study
constexpr int kMaxSampleSizes = 200;                        // sample sizes in one power run
constexpr long long kMaxSimulatedInPowerRun = 100'000'000;  // participants x simulations

// "10:40:5" (from:to:step), "19" or "10,19,30": at most kMaxSampleSizes sizes, each 2 to
// kMaxStudyParticipants.
std::vector<int> ParseRange(const std::string& s) {
  std::vector<int> out;
  const std::string limits = " (2 to " + std::to_string(kMaxStudyParticipants) + ", at most " +
                             std::to_string(kMaxSampleSizes) + " sizes)";
  if (s.find(':') != std::string::npos) {
    int a = 0, b = 0, c = 1;
    if (std::sscanf(s.c_str(), "%d:%d:%d", &a, &b, &c) < 2 || c <= 0 || a < 2 || b < a ||
        b > kMaxStudyParticipants || (b - a) / c + 1 > kMaxSampleSizes)
      throw InputError("--participants", 0, "'" + s + "' is not FROM:TO:STEP" + limits);
    for (int n = a; n <= b; n += c) out.push_back(n);
    return out;
  }
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) {
    const long n = std::atol(item.c_str());
    if (n < 2 || n > kMaxStudyParticipants || out.size() >= kMaxSampleSizes)
      throw InputError("--participants", 0, "'" + item + "' is out of range" + limits);
    out.push_back(static_cast<int>(n));
  }
  return out;
}
}  // namespace

// A shipped protocol written into the demo folder, read and resolved against its stimuli.
protocol::Protocol ShippedProtocol(const fs::path& root, const char* file, const char* text) {
  WriteFileAtomically(root / file, text);
  protocol::Protocol p = protocol::ReadProtocol(root / file);
  protocol::ResolvePairs(p, root / "stimuli");
  return p;
}

// One simulated participant of quick.toml in the real window: on the display in DISPLAY,
// else on an Xvfb started for it, else skipped with a note.
void RunVisualSession(const fs::path& root) {
  pid_t xvfb = 0;
  if (!std::getenv("DISPLAY")) {
    if (!fs::exists("/usr/bin/Xvfb")) {
      std::printf("           skipped: no display and no Xvfb (apt-get install xvfb)\n");
      return;
    }
    // The first display number without an X server lock file.
    int n = 70;
    while (n < 90 && fs::exists("/tmp/.X" + std::to_string(n) + "-lock")) ++n;
    const std::string disp = ":" + std::to_string(n);
    char arg0[] = "Xvfb", arg2[] = "-screen", arg3[] = "0", arg4[] = "1280x1024x24";
    std::string d = disp;
    char* argv[] = {arg0, d.data(), arg2, arg3, arg4, nullptr};
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    if (posix_spawn(&xvfb, "/usr/bin/Xvfb", &fa, nullptr, argv, environ) != 0) xvfb = 0;
    posix_spawn_file_actions_destroy(&fa);
    if (!xvfb) {
      std::printf("           skipped: Xvfb could not be started\n");
      return;
    }
    ::setenv("DISPLAY", disp.c_str(), 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    std::printf("           on Xvfb %s (no vsync: paced timing)\n", disp.c_str());
  }
  try {
    const protocol::Protocol q = ShippedProtocol(root, "quick.toml", kQuickToml);
    fs::remove_all(root / "visual_study");
    store::StudyStore vs(root / "visual_study");
    vs.SetStudyValue("name", q.name);
    present::SessionOptions o = VisualAutopilot(q, "V01", 1, 1);
    const present::SessionSummary r = present::RunSession(q, vs, o);
    for (const auto& w : r.warnings) std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
    std::printf("           %d trials in the window, %d dropped refreshes, timing %s; %s\n",
                r.trials, r.dropped_refreshes, r.timing_mode.c_str(),
                (root / "visual_study" / "study.sqlite").c_str());
  } catch (const InputError& e) {
    std::printf("           skipped: %s\n", e.what());
  }
  if (xvfb) {
    ::kill(xvfb, SIGTERM);
    ::waitpid(xvfb, nullptr, 0);
    ::unsetenv("DISPLAY");
  }
}

void AddPowerCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "power", "Power of the per-expression t tests and the ANOVA by simulating whole studies");
  struct Args {
    std::string protocol, stimuli, participants = "10:40:5", out = "results/power";
    simulate::PowerOptions o;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--protocol", a->protocol, "Protocol TOML")->required();
  cmd->add_option("--stimuli", a->stimuli, "Stimulus set (head speeds from its manifest)");
  cmd->add_option("--participants", a->participants, "Sample sizes FROM:TO:STEP or a list")
      ->capture_default_str();
  cmd->add_option("--simulations", a->o.simulations, "Simulated studies per sample size")
      ->check(WholeNumber(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--seed", a->o.seed, "Seed")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--speed-slope", a->o.model.speed_slope,
                  "Observer model: logit change per SD of head speed")
      ->check(FiniteNumber())
      ->capture_default_str();
  cmd->add_option("--intercept", a->o.model.intercept, "Observer model: logit of preferring A")
      ->check(FiniteNumber())
      ->capture_default_str();
  cmd->add_option("--out", a->out, "Folder for power.csv and power.png")->capture_default_str();
  cmd->callback([a] {
    if (a->o.simulations < 1 || a->o.simulations > 1000000)
      throw InputError("--simulations", 0, "must be 1 to 1000000");
    a->o.participants = ParseRange(a->participants);
    // The work is the simulated participants in all: bounded, so no request runs for days.
    long long total = 0;
    for (int n : a->o.participants) total += static_cast<long long>(n) * a->o.simulations;
    if (total > kMaxSimulatedInPowerRun)
      throw InputError("--simulations", 0,
                       "asks for " + std::to_string(total) +
                           " simulated participants in all (sample sizes x simulations), over "
                           "the limit of 100,000,000");
    protocol::Protocol p = protocol::ReadProtocol(a->protocol);
    protocol::ResolvePairs(p, a->stimuli);
    const auto t0 = std::chrono::steady_clock::now();
    AtomicFolder folder(a->out, "power.csv");  // refused before the work, written whole after
    const auto points = simulate::EstimatePower(p, a->o);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::string csv = "participants,anova,any_expression";
    for (const auto& pair : p.pairs) csv += "," + pair.expression;
    csv += "\n";
    report::Panel panel{
        "power by simulation (" + std::to_string(a->o.simulations) + " studies per n)",
        "participants",
        "power",
        {}};
    report::Series anova{"RM ANOVA", {}, {}};
    std::vector<report::Series> expr(p.pairs.size());
    for (size_t e = 0; e < p.pairs.size(); ++e) expr[e].label = p.pairs[e].expression;
    std::printf("%-14s %8s %8s  per expression\n", "participants", "ANOVA", "any");
    for (const auto& pt : points) {
      std::printf("%-14d %8.3f %8.3f ", pt.participants, pt.anova_power, pt.any_expression_power);
      char b[64];
      std::snprintf(b, sizeof b, "%d,%.4f,%.4f", pt.participants, pt.anova_power,
                    pt.any_expression_power);
      csv += b;
      for (size_t e = 0; e < pt.expression_power.size(); ++e) {
        std::printf(" %.2f", pt.expression_power[e]);
        std::snprintf(b, sizeof b, ",%.4f", pt.expression_power[e]);
        csv += b;
        expr[e].x.push_back(pt.participants), expr[e].y.push_back(pt.expression_power[e]);
      }
      csv += "\n";
      std::printf("\n");
      anova.x.push_back(pt.participants), anova.y.push_back(pt.anova_power);
    }
    panel.series.push_back(anova);
    for (auto& e : expr) panel.series.push_back(e);
    WriteFileAtomically(folder.staging() / "power.csv", csv);
    report::WriteLinePanels({panel}, folder.staging() / "power.png", 1000, 600);
    folder.Commit();
    std::printf(
        "SIMULATED studies of the observer model (not real data); %d x %zu studies in %.2f "
        "s\nwrote %s\n",
        a->o.simulations, points.size(), s, (fs::path(a->out) / "power.csv").c_str());
  });
}

void AddDemoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "demo",
      "The whole pipeline on the built-in data: actors, stimuli, 19 simulated participants, "
      "export, analysis and the paper-versus-ours table");
  auto out = std::make_shared<std::string>("results/demo");
  auto seed = std::make_shared<uint64_t>(1);
  auto participants = std::make_shared<int>(19);
  cmd->add_option("--out", *out, "Folder to write")->capture_default_str();
  cmd->add_option("--seed", *seed, "Seed of the actors and the simulated participants")
      ->check(SeedNumber())
      ->capture_default_str();
  cmd->add_option("--participants", *participants, "Simulated participants")
      ->check(WholeNumber(2, 1000))
      ->capture_default_str();
  cmd->callback([out, seed, participants] {
    if (*participants < 2 || *participants > 1000)
      throw InputError("--participants", 0, "must be 2 to 1000");
    const auto t0 = std::chrono::steady_clock::now();
    auto stage = [&](const char* what) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("[demo %6.1f s] %s\n", s, what);
      std::fflush(stdout);
    };
    // Built under a temporary name and renamed at the end: a demo that fails half-way
    // leaves nothing, and an earlier demo stays until the new one is whole.
    AtomicFolder folder(*out, "report.html");
    const fs::path root = folder.staging();
    stage("1/6 writing the built-in actors");
    actors::ActorDatasetOptions ao;
    ao.seed = *seed;
    ao.quiet = true;
    actors::WriteActorDataset(root / "actors", ao);
    stage("2/6 building the stimulus set (24 movies)");
    stimulus_set::StimulusSetOptions so = stimulus_set::ActorsStimulusOptions(root / "actors");
    so.quiet = true;
    const stimulus_set::StimulusSetSummary ss =
        stimulus_set::BuildStimulusSet(so, root / "stimuli");
    std::printf("           %s\n", ss.BriefReport().c_str());
    stage("3/6 running SIMULATED participants through protocols/curio2006.toml (data-only)");
    const protocol::Protocol p = ShippedProtocol(root, "curio2006.toml", kCurio2006Toml);
    fs::remove_all(root / "study");
    {
      store::StudyStore st(root / "study");
      st.SetStudyValue("name", p.name);
      st.SetStudyValue("stimuli", fs::absolute(root / "stimuli").string());
      const simulate::SimulationSummary sim = simulate::Simulate(p, st, *participants, *seed);
      std::printf(
          "           %d simulated participants, %d trials (these are not real observers)\n",
          sim.participants, sim.trials);
      stage("4/6 one SIMULATED visual session of protocols/quick.toml in a real window");
      RunVisualSession(root);
      stage("5/6 exporting");
      exporting::ExportStudy(st, root / "export");
      stage("6/6 analysing");
      study::StudyTables t = exporting::StudyTablesFrom(st);
      t.figure5 = study::ReadWeightCourses(root / "stimuli" / "manifest.json", "Happy");
      const study::StudyResults r = study::AnalyzeStudy(t);
      report::WriteStudyReport(r, root);
      st.SetStudyValue("stimuli", fs::absolute(fs::path(*out) / "stimuli").string());
      std::printf(
          "\nThe participants are SIMULATED (observer model of runner/simulate/observer.h); the "
          "paper's\n"
          "values come from 19 real observers.\n\n%s\nreport: %s\n",
          report::PaperTable(r).c_str(), (fs::path(*out) / "report.html").c_str());
    }
    folder.Commit();
    stage("done");
  });
}

}  // namespace facestudy::cli
