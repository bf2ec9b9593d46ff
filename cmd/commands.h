#pragma once
// The subcommands of `facestudy`. Each Add*Command registers its options on `app` and a
// callback that runs it; the callback throws InputError for bad input (exit 2).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/study/ratings.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"
#include "runner/store/study_store.h"

namespace facestudy::cli {

void AddActorsCommand(CLI::App& app);
void AddFaceAssetCommand(CLI::App& app);
void AddConvertCommand(CLI::App& app);
void AddInspectCommand(CLI::App& app);
void AddSolveCommand(CLI::App& app);
void AddAnalyzeCommand(CLI::App& app);
// `analyze --ratings FILE --out DIR` (analyze_ratings.cpp).
// `exclusions`: observers that the screening rejects are left out; `reference`: the
// reference condition, or empty.
void AnalyzeRatings(const std::string& file, const std::string& reference, const std::string& out,
                    bool exclusions);
// The same of a table already read (a rating study's, exporting::RatingsTableOf); an empty
// `reference` takes the table's own (the study design's).
void AnalyzeRatingsTable(const study::RatingsTable& table, const std::string& reference,
                         const std::string& out, bool exclusions);
void AddStimuliCommand(CLI::App& app);
// `stimuli sequences` under `stimuli` (stimuli_sequences.cpp).
CLI::App* AddSequencesCommand(CLI::App& stimuli);
void AddImportCommand(CLI::App& app);
void AddPlanCommand(CLI::App& app);
void AddCatchCommand(CLI::App& app);
void AddSimulateCommand(CLI::App& app);
void AddExportCommand(CLI::App& app);
void AddPowerCommand(CLI::App& app);
void AddObserverCommand(CLI::App& app);
void AddDemoCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddServeCommand(CLI::App& app);
void AddLinksCommand(CLI::App& app);
void AddApprovalsCommand(CLI::App& app);

// --speed-slope, --intercept, --lapse (with `lapse`) into `model` and --observer FILE into
// `observer`, on `cmd` (shared_helpers.cpp).
void AddObserverOptions(CLI::App* cmd, simulate::ObserverModel& model, std::string& observer,
                        bool lapse);

// The observer model of a command: simulate::ObserverModelOf(`file`) with each of
// --intercept, --speed-slope and --lapse that `cmd` was given, and each worth of `flags`
// (--worth), taken from `flags` as overrides (runner/simulate/observer_overrides.h).
simulate::ObserverModel ObserverFromOptions(const CLI::App& cmd, const std::string& file,
                                            const simulate::ObserverModel& flags);

// Option checks shared by the commands: a finite number (NaN and inf refused, which
// CLI::Range lets through), and the limits of work a number may ask for.
const CLI::Validator& FiniteNumber();
// A unit of length, mm, cm or m in any case (facestudy/common/units.h), written back as
// its one spelling.
const CLI::Validator& LengthUnitFlag();
inline constexpr int kMaxSimulatedParticipants = 10000;
// A whole number from lo to hi: "'abc' is not a whole number", "99 is not in 0 to 16"
// (CLI::Range says "not in range" of text that is no number). shared_helpers.cpp.
CLI::Validator WholeNumber(long long lo, long long hi);
// A seed: a whole number from 0 to 2^64-1, said so in words (CLI::NonNegativeNumber
// prints the range of a double, 309 digits).
const CLI::Validator& SeedNumber();

// Prints a reader's warnings as `facestudy: warning: <file>: <warning>` on stderr.
void PrintWarnings(const std::string& file, const std::vector<std::string>& warnings);

// A library message with each Options field it names (`lowpass_hz`, OptionField) as the
// command line's flag (--lowpass-hz).
std::string WithFlags(const std::string& text);

}  // namespace facestudy::cli
