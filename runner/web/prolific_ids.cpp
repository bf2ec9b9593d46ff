#include "runner/web/prolific_ids.h"

#include <vector>

#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "runner/web/private_file.h"

namespace facestudy::web {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kColumns = {"participant", "prolific_pid", "study_id", "session_id",
                                           "joined"};

}  // namespace

std::map<std::string, ProlificId> ReadProlificIds(const fs::path& study) {
  const fs::path file = study / kProlificIdsFile;
  std::map<std::string, ProlificId> out;
  if (!fs::exists(file)) return out;
  const CsvTable t = ReadCsvTable(file);
  t.Require(kColumns);
  const int p = t.Column("participant"), pid = t.Column("prolific_pid"), s = t.Column("study_id"),
            se = t.Column("session_id"), j = t.Column("joined");
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    if (row[p].empty() || row[pid].empty())
      throw InputError(file.string(), t.lines[r], "a row without its participant or prolific_pid");
    out[row[p]] = {row[pid], row[s], row[se], row[j]};
  }
  return out;
}

void WriteProlificIds(const fs::path& study, const std::map<std::string, ProlificId>& ids) {
  std::vector<std::vector<std::string>> rows = {kColumns};
  for (const auto& [participant, id] : ids)
    rows.push_back({participant, id.prolific_pid, id.study_id, id.session_id, id.joined});
  WritePrivateFile(study / kProlificIdsFile, FormatCsv(rows));
}

}  // namespace facestudy::web
