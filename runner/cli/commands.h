#pragma once
// The subcommands of `facestudy`. Each Add*Command registers its options on `app` and a
// callback that runs it; the callback throws InputError for bad input (exit 2).

#include <CLI/CLI.hpp>

namespace facestudy::cli {

void AddActorsCommand(CLI::App& app);
void AddConvertCommand(CLI::App& app);
void AddInspectCommand(CLI::App& app);
void AddSolveCommand(CLI::App& app);
void AddAnalyzeCommand(CLI::App& app);
void AddStimuliCommand(CLI::App& app);
void AddSimulateCommand(CLI::App& app);
void AddExportCommand(CLI::App& app);
void AddPowerCommand(CLI::App& app);
void AddDemoCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);

// Prints a reader's warnings as `facestudy: warning: <file>: <warning>` on stderr.
void PrintWarnings(const std::string& file, const std::vector<std::string>& warnings);

}  // namespace facestudy::cli
