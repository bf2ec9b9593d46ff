// facestudy export: a study as a BIDS dataset.
#include <cstdio>
#include <filesystem>
#include <string>

#include "cmd/commands.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "runner/export/study_export.h"
#include "runner/store/study_store.h"

namespace facestudy::cli {

namespace fs = std::filesystem;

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
