#pragma once
// power.csv: the power of simulated studies by sample size, what `facestudy power` writes
// (runner/simulate/power_study.h). The one reader and writer of the format:
//   participants,<test>,<test>,...
//   10,0.1234,0.5678,...
// One row per sample size, in the order simulated; each power is the fraction of the
// simulated studies in which the column's test was significant (0 to 1), written with
// 4 decimals. Column names are written through FormatCsv, so a name holding a comma (a
// condition's, in "<first>_vs_<second>") is quoted and reads back whole.

#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::formats {

struct PowerTable {
  std::vector<std::string> columns;        // C test names, after "participants"
  std::vector<int> participants;           // N sample sizes (participants per study)
  std::vector<std::vector<double>> power;  // N x C fractions of studies, 0 to 1
};

// The table as CSV text (header and N rows, '\n'-terminated). Throws std::invalid_argument
// when a row of `power` is not C wide or `power` is not N long (a programmer's error).
std::string FormatPowerTable(const PowerTable& table);

// Writes FormatPowerTable(table) to `path` atomically.
void WritePowerTable(const PowerTable& table, const std::filesystem::path& path);

// Reads power.csv; `name` (ParsePowerTable) names the text in messages. Throws
// InputError(file, line, ...) for an unreadable or empty file, a first column other than
// participants, a sample size that is not a whole number of at least 1, or a power that
// is not a number from 0 to 1.
PowerTable ReadPowerTable(const std::filesystem::path& path);
PowerTable ParsePowerTable(const std::string& text, const std::string& name);

}  // namespace facestudy::formats
