// facestudy: the command line. Parses arguments, runs one subcommand of the library and
// maps outcomes to exit codes: 0 success, 2 bad input (one line
// `facestudy: <file>[:<line>]: <problem>`), 1 internal failure.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "cmd/commands.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/progress.h"
#include "facestudy/common/version.h"

namespace {

// The command named by argv[1] is one of `app`'s, or an option (--help, --version).
bool KnownCommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return true;
  for (const CLI::App* sub : app.get_subcommands(nullptr))
    if (sub->get_name() == argv[1]) return true;
  return false;
}

// Parses the arguments and runs the command; the outcome as the exit code.
int Run(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "facestudy: %s (see facestudy --help)\n", e.what());
    return 2;
  } catch (const facestudy::InputError& e) {
    std::fprintf(stderr, "facestudy: %s\n", facestudy::cli::WithFlags(e.what()).c_str());
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // The disk, not the program: a read-only or full folder, a path that is not a folder.
    const std::string where = e.path1().empty() ? std::string("output") : e.path1().string();
    std::fprintf(stderr, "facestudy: %s\n",
                 facestudy::InputError(where, 0, e.code().message()).what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "facestudy: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "facestudy: stimuli, 2AFC experiments and analysis for perception research on "
      "facial animation (after Curio et al. 2006)",
      "facestudy"};
  app.set_version_flag("--version", facestudy::kVersion);
  // The libraries' progress of long work, on stderr (they write nothing themselves).
  facestudy::SetProgressSink([](const std::string& text) {
    std::fputs(text.c_str(), stderr);
    std::fflush(stderr);
  });
  app.require_subcommand(1);
  facestudy::cli::AddActorsCommand(app);
  facestudy::cli::AddFaceAssetCommand(app);
  facestudy::cli::AddConvertCommand(app);
  facestudy::cli::AddInspectCommand(app);
  facestudy::cli::AddSolveCommand(app);
  facestudy::cli::AddStimuliCommand(app);
  facestudy::cli::AddImportCommand(app);
  facestudy::cli::AddPlanCommand(app);
  facestudy::cli::AddCatchCommand(app);
  facestudy::cli::AddRunCommand(app);
  facestudy::cli::AddServeCommand(app);
  facestudy::cli::AddLinksCommand(app);
  facestudy::cli::AddApprovalsCommand(app);
  facestudy::cli::AddSimulateCommand(app);
  facestudy::cli::AddExportCommand(app);
  facestudy::cli::AddAnalyzeCommand(app);
  facestudy::cli::AddPowerCommand(app);
  facestudy::cli::AddObserverCommand(app);
  facestudy::cli::AddDemoCommand(app);
  // A mistyped command is named, not answered with "a subcommand is required".
  if (!KnownCommand(app, argc, argv)) {
    std::fprintf(
        stderr, "facestudy: %s\n",
        facestudy::InputError(argv[1], 0, "unknown command (see facestudy --help)").what());
    return 2;
  }
  return Run(app, argc, argv);
}
