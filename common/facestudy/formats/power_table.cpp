#include "facestudy/formats/power_table.h"

#include <climits>
#include <stdexcept>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/number_text.h"
#include "facestudy/common/text_fields.h"

namespace facestudy::formats {

namespace {

constexpr const char* kParticipants = "participants";

PowerTable FromCsv(const CsvTable& t) {
  if (t.header.empty() || t.header[0] != kParticipants)
    throw InputError(t.file, 1, "the first column is not participants");
  PowerTable out;
  out.columns.assign(t.header.begin() + 1, t.header.end());
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::vector<std::string>& r = t.rows[i];
    out.participants.push_back(
        static_cast<int>(ParseInteger(r[0], t.file, t.lines[i], kParticipants, 1, INT_MAX)));
    std::vector<double> row;
    for (size_t c = 1; c < r.size(); ++c) {
      const double v = CsvNumber(r[c], t, i, t.header[c]);
      if (!(v >= 0 && v <= 1))
        throw InputError(t.file, t.lines[i], t.header[c] + " '" + r[c] + "' is not from 0 to 1");
      row.push_back(v);
    }
    out.power.push_back(row);
  }
  return out;
}

}  // namespace

std::string FormatPowerTable(const PowerTable& table) {
  if (table.power.size() != table.participants.size())
    throw std::invalid_argument("power table: " + std::to_string(table.power.size()) +
                                " rows of power for " + std::to_string(table.participants.size()) +
                                " sample sizes");
  std::vector<std::vector<std::string>> rows{{kParticipants}};
  rows[0].insert(rows[0].end(), table.columns.begin(), table.columns.end());
  for (size_t i = 0; i < table.participants.size(); ++i) {
    if (table.power[i].size() != table.columns.size())
      throw std::invalid_argument("power table: a row of " + std::to_string(table.power[i].size()) +
                                  " powers for " + std::to_string(table.columns.size()) +
                                  " columns");
    rows.push_back({std::to_string(table.participants[i])});
    for (double v : table.power[i]) rows.back().push_back(NumberText("%.4f", v));
  }
  return FormatCsv(rows);
}

void WritePowerTable(const PowerTable& table, const std::filesystem::path& path) {
  WriteFileAtomically(path, FormatPowerTable(table));
}

PowerTable ReadPowerTable(const std::filesystem::path& path) {
  return FromCsv(ReadCsvTable(path));
}

PowerTable ParsePowerTable(const std::string& text, const std::string& name) {
  return FromCsv(ParseCsvTable(text, name));
}

}  // namespace facestudy::formats
