#pragma once
// CSV (RFC 4180: comma-separated, fields holding a comma, a double quote or a line break
// are double-quoted with "" for a quote) and TSV tables with a header row. The reader
// keeps the source line of every row for error messages; the writer quotes exactly the
// fields that need it, so what it writes the reader reads back field for field.
//
// Not handled: TSV fields holding a tab or a line break (BIDS forbids them; the writer
// refuses them rather than write a table that reads back differently).

#include <filesystem>
#include <string>
#include <vector>

namespace facestudy {

struct CsvTable {
  std::string file;                            // the path as given, for messages
  std::vector<std::string> header;             // H names
  std::vector<std::vector<std::string>> rows;  // R rows x H fields
  std::vector<int> lines;                      // R: 1-based source line of each row

  // Column index of `name`, or -1.
  int Column(const std::string& name) const;
  // Throws InputError(file, 1, "missing columns: a, b") unless every name is present.
  void Require(const std::vector<std::string>& names) const;
};

// Reads a table; the separator is a tab for .tsv, a comma otherwise. Throws InputError for
// an unreadable file, an empty one, an unterminated quote, or a row of another width.
CsvTable ReadCsvTable(const std::filesystem::path& path);
CsvTable ParseCsvTable(const std::string& text, const std::string& name, char sep = ',');

// The number in `text`, cell `column` of row `row` of `t` (finite; empty gives NaN when
// allow_empty). Throws InputError(file, the row's line, "<column> '<text>' is not a number"
// or "<column> is empty").
double CsvNumber(const std::string& text, const CsvTable& t, size_t row, const std::string& column,
                 bool allow_empty = false);

// One CSV field, quoted when it holds a comma, a quote, a CR or a LF (RFC 4180).
std::string CsvField(const std::string& value);

// Rows (each of any width) as CSV text, one '\n'-terminated line per row.
std::string FormatCsv(const std::vector<std::vector<std::string>>& rows);

// Rows as TSV text. Throws std::invalid_argument for a field holding a tab, CR or LF
// (callers validate names before they reach a table).
std::string FormatTsv(const std::vector<std::vector<std::string>>& rows);

}  // namespace facestudy
