// facestudy export: a study as a BIDS dataset (runner/export/study_export.h).
#include <cstdio>
#include <memory>
#include <string>

#include "cmd/commands.h"
#include "runner/export/study_export.h"

namespace facestudy::cli {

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
    std::printf("%s\n", exporting::ExportStudyFolder(*study, *out).BriefReport().c_str());
  });
}

}  // namespace facestudy::cli
