#include "facestudy/common/csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "facestudy/common/input_error.h"
#include "facestudy/common/regular_file.h"

namespace facestudy {

int CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

void CsvTable::Require(const std::vector<std::string>& names) const {
  std::string missing;
  for (const auto& n : names)
    if (Column(n) < 0) missing += (missing.empty() ? "" : ", ") + n;
  if (!missing.empty()) throw InputError(file, 1, "missing columns: " + missing);
}

CsvTable ParseCsvTable(const std::string& text, const std::string& name, char sep) {
  CsvTable t;
  t.file = name;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  int line = 1, row_line = 1;
  auto end_row = [&]() {
    row.push_back(field);
    field.clear();
    const bool blank = row.size() == 1 && row[0].empty();
    if (!blank) {
      if (t.header.empty()) {
        t.header = row;
      } else {
        if (row.size() != t.header.size())
          throw InputError(name, row_line,
                           "row has " + std::to_string(row.size()) + " fields, the header " +
                               std::to_string(t.header.size()));
        t.rows.push_back(row);
        t.lines.push_back(row_line);
      }
    }
    row.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    any = true;
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"')
          field += '"', ++i;
        else
          quoted = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
    } else if (c == '"' && field.empty()) {
      quoted = true;
    } else if (c == sep) {
      row.push_back(field);
      field.clear();
    } else if (c == '\n') {
      end_row();
      row_line = ++line;
    } else if (c != '\r') {
      field += c;
    }
  }
  if (quoted) throw InputError(name, row_line, "unterminated quoted field");
  if (!field.empty() || !row.empty()) end_row();
  if (!any || t.header.empty()) throw InputError(name, 1, "empty file");
  // A UTF-8 byte-order mark before the first header name.
  if (t.header[0].size() >= 3 && t.header[0].compare(0, 3, "\xEF\xBB\xBF") == 0)
    t.header[0].erase(0, 3);
  return t;
}

CsvTable ReadCsvTable(const std::filesystem::path& path) {
  RequireRegularFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "cannot be opened");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ParseCsvTable(text, path.string(), path.extension() == ".tsv" ? '\t' : ',');
}

double CsvNumber(const std::string& text, const CsvTable& t, size_t row, const std::string& column,
                 bool allow_empty) {
  if (text.empty()) {
    if (allow_empty) return std::nan("");
    throw InputError(t.file, t.lines[row], column + " is empty");
  }
  double v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v))
    throw InputError(t.file, t.lines[row], column + " '" + text + "' is not a number");
  return v;
}

std::string CsvField(const std::string& value) {
  if (value.find_first_of(",\"\r\n") == std::string::npos) return value;
  std::string out = "\"";
  for (char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string FormatCsv(const std::vector<std::vector<std::string>>& rows) {
  std::string out;
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) out += ',';
      out += CsvField(row[i]);
    }
    out += '\n';
  }
  return out;
}

std::string FormatTsv(const std::vector<std::vector<std::string>>& rows) {
  std::string out;
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (row[i].find_first_of("\t\r\n") != std::string::npos)
        throw std::invalid_argument("TSV field holds a tab or line break: " + row[i]);
      if (i) out += '\t';
      out += row[i];
    }
    out += '\n';
  }
  return out;
}

}  // namespace facestudy
