#pragma once
// A CSV (RFC 4180: commas, double-quoted fields with "" escapes) or TSV table with a
// header row, read with the line number of every row kept for error messages.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace facestudy::study {

struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // 1-based source line of each row

  // Column index of `name`, or -1.
  int Column(const std::string& name) const;
  // Throws InputError(file, 1, "missing columns: a, b") unless every name is present.
  void Require(const std::vector<std::string>& names) const;
};

// Reads a table; the separator is a tab for .tsv, a comma otherwise. Throws InputError for
// an unreadable file, an empty one, an unterminated quote, or a row of another width.
CsvTable ReadCsvTable(const std::filesystem::path& path);
CsvTable ParseCsvTable(const std::string& text, const std::string& name, char sep = ',');

}  // namespace facestudy::study
