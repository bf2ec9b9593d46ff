#include "facestudy/formats/bids_dataset.h"

#include <nlohmann/json.hpp>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"

namespace facestudy::formats {

using nlohmann::json;

void WriteDatasetDescription(const BidsDescription& d, const std::filesystem::path& dir) {
  json generator = {{"Name", "facestudy"}, {"Version", d.version}};
  if (!d.generated.empty()) generator["Description"] = d.generated;
  const json j = {{"Name", d.name},
                  {"BIDSVersion", kBidsVersion},
                  {"DatasetType", d.dataset_type},
                  {"GeneratedBy", json::array({generator})}};
  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir / "dataset_description.json", j.dump(2) + "\n");
}

int WriteParticipantsTsv(const ParticipantsTable& t, const std::filesystem::path& dir) {
  std::vector<std::vector<std::string>> rows(1, {"participant_id"});
  json sidecar = {{"participant_id", {{"Description", "the participant: sub-<id>"}}}};
  for (const ParticipantsColumn& c : t.columns) {
    rows[0].push_back(c.name);
    json& d = sidecar[c.name] = {{"Description", c.description}};
    if (!c.levels.empty()) {
      d["Levels"] = json::object();
      for (const auto& [value, meaning] : c.levels) d["Levels"][value] = meaning;
    }
    if (!c.units.empty()) d["Units"] = c.units;
  }
  for (size_t p = 0; p < t.participants.size(); ++p) {
    rows.push_back({"sub-" + t.participants[p]});
    for (const std::string& v : t.values[p]) rows.back().push_back(v.empty() ? "n/a" : v);
  }
  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir / "participants.tsv", FormatTsv(rows));
  WriteFileAtomically(dir / "participants.json", sidecar.dump(2) + "\n");
  return 2;
}

ParticipantsTable ReadParticipantsTsv(const std::filesystem::path& path) {
  const CsvTable t = ReadCsvTable(path);
  if (t.header.empty() || t.header[0] != "participant_id")
    throw InputError(t.file, 1, "the first column is not participant_id");
  ParticipantsTable out;
  for (size_t c = 1; c < t.header.size(); ++c) out.columns.push_back({t.header[c], ""});
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string& id = t.rows[i][0];
    if (id.rfind("sub-", 0) != 0 || id.size() == 4)
      throw InputError(t.file, t.lines[i], "participant_id '" + id + "' is not sub-<id>");
    out.participants.push_back(id.substr(4));
    std::vector<std::string> values(t.rows[i].begin() + 1, t.rows[i].end());
    for (std::string& v : values)
      if (v == "n/a") v.clear();
    out.values.push_back(values);
  }
  return out;
}

}  // namespace facestudy::formats
