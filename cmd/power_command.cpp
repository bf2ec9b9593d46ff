// facestudy power: the power of the per-expression t tests and the ANOVA, by simulating
// whole studies.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "analysis/report/line_plot.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/formats/study_tables.h"
#include "cmd/commands.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer_file.h"
#include "runner/simulate/pilot_observer.h"
#include "runner/simulate/pilot_power.h"
#include "runner/simulate/power.h"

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

// The power curve as a table (printed and as power.csv) and its figure (power.png) in
// `dir`.
void WritePowerCurve(const protocol::Protocol& p, const std::vector<simulate::PowerPoint>& points,
                     int simulations, const fs::path& dir) {
  std::string csv = "participants,anova,any_expression";
  for (const auto& pair : p.pairs) csv += "," + pair.expression;
  csv += "\n";
  report::Panel panel{"power by simulation (" + std::to_string(simulations) + " studies per n)",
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
  WriteFileAtomically(dir / "power.csv", csv);
  report::WriteLinePanels({panel}, dir / "power.png", 1000, 600);
}

// Power from a pilot: the table (printed and power.csv) and its figure (power.png).
void WritePilotPowerCurve(const simulate::PilotModel& m,
                          const std::vector<simulate::PilotPowerPoint>& points, int simulations,
                          const fs::path& dir, const std::string& source = "the pilot") {
  std::string csv = "participants,all_pairs";
  report::Panel panel{
      "power from " + source + " (" + std::to_string(simulations) + " studies per n)",
      "participants",
      "power",
      {}};
  std::vector<report::Series> pair(m.condition_pairs.size());
  std::printf("%-14s %8s  per pair of conditions (", "participants", "all");
  for (size_t k = 0; k < m.condition_pairs.size(); ++k) {
    const std::string name = m.condition_pairs[k].first + "_vs_" + m.condition_pairs[k].second;
    csv += "," + name;
    pair[k].label = m.condition_pairs[k].first + " / " + m.condition_pairs[k].second;
    std::printf("%s%s", k ? ", " : "", pair[k].label.c_str());
  }
  std::printf(")\n");
  csv += "\n";
  report::Series all{"every pair", {}, {}};
  for (const auto& pt : points) {
    char b[64];
    std::printf("%-14d %8.3f ", pt.participants, pt.all_pairs_power);
    std::snprintf(b, sizeof b, "%d,%.4f", pt.participants, pt.all_pairs_power);
    csv += b;
    for (size_t k = 0; k < pt.pair_power.size(); ++k) {
      std::printf(" %.2f", pt.pair_power[k]);
      std::snprintf(b, sizeof b, ",%.4f", pt.pair_power[k]);
      csv += b;
      pair[k].x.push_back(pt.participants), pair[k].y.push_back(pt.pair_power[k]);
    }
    csv += "\n";
    std::printf("\n");
    all.x.push_back(pt.participants), all.y.push_back(pt.all_pairs_power);
  }
  panel.series.push_back(all);
  for (auto& s : pair) panel.series.push_back(s);
  WriteFileAtomically(dir / "power.csv", csv);
  report::WriteLinePanels({panel}, dir / "power.png", 1000, 600);
}

// Power from a pilot's trials (its per-item model), and the observer model fitted to them
// written beside as observer.toml, its values printed beside the built-in ones.
void PilotPower(const protocol::Protocol& p, const std::string& pilot_file,
                const simulate::PowerOptions& o, const fs::path& dir) {
  const std::vector<formats::Trial> pilot = formats::ReadTrials(pilot_file);
  const simulate::PilotModel m = simulate::FitPilot(pilot, p, pilot_file);
  std::printf(
      "pilot: %d participants, %d trials of the design; spread between participants "
      "%.3f log-odds (SD)\n",
      m.participants, m.trials, m.participant_sd);
  const simulate::PilotObserverFit fit = simulate::FitPilotObserver(pilot, p, pilot_file);
  const simulate::ObserverModel built_in;
  std::printf("\nthe observer model fitted to the pilot (observer.toml; %s)\n%-22s %10s %10s\n",
              fit.glmm.BriefReport().c_str(), "parameter", "built-in", "pilot");
  for (const std::string& c : fit.conditions)
    std::printf("%-22s %10.4f %10.4f\n", ("worth " + c).c_str(), 0.0, fit.model.worth.at(c));
  std::printf("%-22s %10.4f %10.4f\n%-22s %10.4f %10.4f\n%-22s %10.4f %s\n\n", "bias_sd",
              built_in.bias_sd, fit.model.bias_sd, "side_sd", built_in.side_sd, fit.model.side_sd,
              "lapse", built_in.lapse, "0 (in the worths)");
  char comment[512];
  std::snprintf(comment, sizeof comment,
                "Fitted by `facestudy power --pilot %s`: %d participants, %d trials.\n"
                "Worths and bias_sd (participant SD) from the Bradley-Terry GLMM (%s);\n"
                "side_sd from the spread of left presses; lapse 0 (the GLMM's worths hold the\n"
                "pilot's lapses already); reaction times are the built-in values.",
                pilot_file.c_str(), fit.participants, fit.trials, fit.glmm.BriefReport().c_str());
  simulate::WriteObserverModel(fit.model, dir / "observer.toml", comment);
  WritePilotPowerCurve(m, simulate::EstimatePilotPower(p, m, o), o.simulations, dir);
}

}  // namespace

void AddPowerCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "power", "Power of the per-expression t tests and the ANOVA by simulating whole studies");
  struct Args {
    std::string protocol, stimuli, participants = "10:40:5", out = "results/power", pilot, observer;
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
  AddObserverOptions(cmd, a->o.model, a->observer, false);
  cmd->add_option("--pilot", a->pilot,
                  "A pilot's trials.csv: power of every condition pair of the protocol's design "
                  "from the pilot's preferences and their spread between participants");
  cmd->add_option("--out", a->out, "Folder for power.csv and power.png")->capture_default_str();
  cmd->callback([a, cmd] {
    a->o.model = ObserverFromOptions(*cmd, a->observer, a->o.model);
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
    auto seconds = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    AtomicFolder folder(a->out, "power.csv");  // refused before the work, written whole after
    if (!a->pilot.empty()) {
      PilotPower(p, a->pilot, a->o, folder.staging());
    } else if (p.condition_pairs != std::vector<std::pair<std::string, std::string>>{{"A", "B"}}) {
      // Other conditions than the paper's: the Bradley-Terry observer of the model.
      const simulate::PilotModel model = simulate::ObserverPowerModel(a->o.model, p);
      WritePilotPowerCurve(model, simulate::EstimatePilotPower(p, model, a->o), a->o.simulations,
                           folder.staging(), "the observer model");
    } else {
      WritePowerCurve(p, simulate::EstimatePower(p, a->o), a->o.simulations, folder.staging());
    }
    folder.Commit();
    std::printf("SIMULATED studies (not real data): %d per sample size, %.2f s\nwrote %s\n",
                a->o.simulations, seconds(), (fs::path(a->out) / "power.csv").c_str());
  });
}

}  // namespace facestudy::cli
