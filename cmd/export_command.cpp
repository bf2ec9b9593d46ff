// facestudy export: a study as a BIDS dataset.
#include <cstdio>
#include <string>

#include "cmd/commands.h"
#include "facestudy/common/atomic_output.h"
#include "runner/export/study_export.h"
#include "runner/store/study_folder.h"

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
    const auto s = store::OpenStudyForReading(*study);
    AtomicFolder folder(*out, "dataset_description.json");  // whole, or not at all
    const int n = exporting::ExportStudy(*s, folder.staging());
    folder.Commit();
    std::printf("wrote %d files to %s\n", n, out->c_str());
  });
}

}  // namespace facestudy::cli
