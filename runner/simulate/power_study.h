#pragma once
// A power study, what `facestudy power` runs: whole studies of a protocol's design
// simulated at several sample sizes, each analysed as a real one would be, and the
// share of them in which each test is significant. The power model (which observers are
// simulated, and which tests count) is chosen by the design and the inputs
// (ChoosePowerModel):
//   - a pilot's trials: the pilot's per-item log-odds and their spread between
//     participants (pilot_power.h), each condition pair of the design tested; the observer
//     model fitted to the pilot (pilot_observer.h) is written beside as observer.toml;
//   - else the paper's design (its one condition pair is A against B): the observer model
//     of observer.h, tested as the paper does (power.h: per-expression t tests and the
//     RM ANOVA);
//   - else (other conditions): the observer model's worths as a power model
//     (ObserverPowerModel), each condition pair tested;
//   - a rating design (acr, dcr, mushra): the observer model's raters (rater.h), each
//     rated condition against the base in the mixed model (rating_power.h).
// It writes power.csv (facestudy/formats/power_table.h) and its figure power.png.
//
// Not here: reading the observer model of a command (--observer and its flags): the caller
// puts it in PowerOptions::model.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "facestudy/formats/power_table.h"
#include "facestudy/formats/study_tables.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/pilot_observer.h"
#include "runner/simulate/pilot_power.h"
#include "runner/simulate/power.h"

namespace facestudy::simulate {

// Limits of the work one power study may ask for, so that no request runs for days.
inline constexpr int kMaxStudyParticipants = 100000;               // per simulated study
inline constexpr int kMaxSampleSizes = 200;                        // sample sizes per study
inline constexpr int kMaxPowerSimulations = 1000000;               // studies per sample size
inline constexpr long long kMaxSimulatedInPowerRun = 100'000'000;  // participants x simulations

// Sample sizes written "FROM:TO:STEP" (from 10 to 40 by 5: "10:40:5"; STEP 1 when left
// out, "10:40"), "19" or a list "10,19,30": each a whole number from 2 to
// kMaxStudyParticipants, at most kMaxSampleSizes of them, in the order written. Throws
// InputError naming the field `participants`: "'<text>' is not FROM:TO:STEP (2 to 100000,
// at most 200 sizes)" for a range that is not three whole numbers (two) with STEP > 0 and
// FROM <= TO in the limits; for a list, ParseIntegerList's message for an item that is no
// whole number in the limits, and "'<text>' is out of range (...)" for none or too many.
std::vector<int> ParseSampleSizes(const std::string& text);

// Which observers a power study simulates (see the top of this header).
enum class PowerModel {
  kPaper,     // the paper's model and tests (EstimatePower)
  kObserver,  // the observer model's worths, each condition pair tested (EstimatePilotPower)
  kPilot,     // a pilot's log-odds, each condition pair tested (EstimatePilotPower)
  kRater,     // a rating design's simulated raters (EstimateRatingPower)
};

// The studies per sample size of a rating design's power study when the command was not
// given a number: each study fits a mixed model, so fewer than a choice design's 1,000.
inline constexpr int kRatingPowerSimulations = 200;

// kRater for a rating design; kPilot when `has_pilot`; else kPaper when `protocol`'s condition
// pairs (resolved) are exactly {A, B}; else kObserver.
PowerModel ChoosePowerModel(const protocol::Protocol& protocol, bool has_pilot);

struct PowerStudyOptions {
  std::filesystem::path protocol;  // the protocol TOML
  std::filesystem::path stimuli;   // its stimulus set (head speeds from the manifest); empty:
                                   // the protocol's
  std::filesystem::path pilot;     // a pilot's trials.csv (formats::ReadTrials); empty: none
  // Sample sizes (ParseSampleSizes), simulated studies per size, seed, alpha (the tests'
  // critical p, 0 to 1 exclusive), and the observer model (unused with a pilot).
  PowerOptions power;
  // False: power.simulations is the command's default, and a rating design takes
  // kRatingPowerSimulations instead.
  bool simulations_chosen = true;
  // A rating design's qualities over the observer model's, "NAME=Q" or "QUESTION:NAME=Q"
  // (rater.h, WithQualities); refused for a design of choices.
  std::vector<std::string> qualities = {};

  // False, with `error` "`<field>`: <problem>", for sample sizes out of their limits,
  // simulations out of 1 to kMaxPowerSimulations, an alpha outside (0, 1), or more than
  // kMaxSimulatedInPowerRun simulated participants in all.
  bool IsValid(std::string* error) const;
};

// What a pilot told the power study (kPilot only).
struct PilotPowerReport {
  std::string file;                    // the pilot's trials, as given
  int participants = 0, trials = 0;    // of the pilot that the power model used (trials of
                                       // its first question: a trial counted once)
  std::vector<std::string> questions;  // Q: the design's question ids ("" for a design of one)
  std::vector<double> participant_sd;  // Q: log-odds, each question's power model's spread
  std::vector<PilotObserverFit> fits;  // Q: the observer model fitted to each question
  // The observer model written as observer.toml: the first question's fit, with each
  // further question's worths as its question_worth.
  PilotObserverFit observer;
};

struct PowerStudySummary {
  PowerModel model = PowerModel::kPaper;
  int simulations = 0;  // studies per sample size
  // power.csv: kPaper: anova, any_expression (at least one expression significant), then
  // one column per expression of the protocol; otherwise all_pairs (every pair significant
  // in the same study), then <first>_vs_<second> per condition pair of the design, and in
  // a design of several questions all_pairs (every pair of every question) then
  // <question>:<first>_vs_<second> per question and pair; kRater: all_conditions, then
  // <condition>_vs_<base> per condition (<question>:... in a design of several questions).
  formats::PowerTable table;
  // For people, one per column after the overall ones (2 for kPaper, 1 otherwise): the
  // expression, or "<first> / <second>" ("<question>: <first> / <second>" in a design of
  // several questions).
  std::vector<std::string> labels;
  std::string base;                       // kRater: the condition the others are tested against
  std::optional<PilotPowerReport> pilot;  // kPilot only
  std::filesystem::path csv;              // power.csv as written (the out folder's); empty
                                          // before RunPowerStudy writes it
  double seconds = 0;                     // wall time of RunPowerStudy, s

  // What `facestudy power` prints: for a pilot, its size and the fitted observer beside
  // the built-in one; the power table (powers to 3 decimals overall, 2 per test); that the
  // studies are simulated, how many, the time, and the file written.
  std::string BriefReport() const;
};

// The power study of `protocol` (pairs resolved) under `options` with no file read or
// written: `pilot` (the trials of `pilot_file`, for messages) when not null. Throws
// InputError(pilot_file, 0, ...) for a pilot FitPilot refuses (fewer than two
// participants, a condition pair of the design it never shows) and for a pilot with a
// rating design (a pilot's trials hold choices).
PowerStudySummary PowerStudy(const protocol::Protocol& protocol, const PowerOptions& options,
                             const std::vector<formats::Trial>* pilot = nullptr,
                             const std::string& pilot_file = {});

// Writes into the folder `dir` (which must exist): power.csv, power.png (1,000 x 600 px:
// power against participants, the first overall column and every test) and, for a pilot,
// observer.toml (observer_file.h) with the fit's provenance as its comment.
void WritePowerStudy(const PowerStudySummary& summary, const std::filesystem::path& dir);

// The whole study: options checked (InputError naming the field, as IsValid says), the
// protocol read and resolved against options.stimuli, the pilot read, the folder `out`
// refused before the work unless it is new, empty or an earlier power study (holding
// power.csv), and written whole after it (AtomicFolder). Sets csv and seconds.
PowerStudySummary RunPowerStudy(const PowerStudyOptions& options, const std::filesystem::path& out);

}  // namespace facestudy::simulate
