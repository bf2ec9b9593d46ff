#include "stimuli/mocap/marker_csv.h"

#include <algorithm>
#include <cmath>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/text_fields.h"

namespace facestudy::mocap {

MarkerSequence ParseMarkerCsv(const std::string& text, const std::string& name) {
  const auto lines = SplitLines(text);
  if (lines.empty()) throw InputError(name, 1, "empty file");
  const auto head = SplitFields(lines[0], ',');
  if (head.size() < 2 || head[0] != "frame" || head[1] != "time_s")
    throw InputError(name, 1, "header must start with 'frame,time_s'");
  if ((head.size() - 2) % 3 != 0)
    throw InputError(name, 1, "expected three columns (_x,_y,_z) per marker");
  MarkerSequence seq;
  for (size_t i = 2; i < head.size(); i += 3) {
    const std::string_view h = head[i];
    if (h.size() < 3 || h.substr(h.size() - 2) != "_x")
      throw InputError(
          name, 1,
          "column " + std::to_string(i + 1) + " '" + std::string(h) + "' should end in _x");
    const std::string label(h.substr(0, h.size() - 2));
    if (head[i + 1] != label + "_y" || head[i + 2] != label + "_z")
      throw InputError(
          name, 1,
          "columns after '" + std::string(h) + "' should be " + label + "_y, " + label + "_z");
    if (std::find(seq.labels.begin(), seq.labels.end(), label) != seq.labels.end())
      throw InputError(name, 1, "marker label '" + label + "' appears twice");
    seq.labels.push_back(label);
  }
  std::vector<std::vector<double>> rows;
  std::vector<double> times;
  long long last_frame = -1;
  for (size_t li = 1; li < lines.size(); ++li) {
    const int line_no = static_cast<int>(li) + 1;
    auto f = SplitFields(lines[li], ',');
    if (f.size() == 1 && f[0].empty()) continue;
    if (f.size() != head.size())
      throw InputError(name, line_no,
                       "row has " + std::to_string(f.size()) + " fields, expected " +
                           std::to_string(head.size()));
    // One row per frame: a frame number that jumps would put every later sample at the
    // wrong time (a missing frame is a row of empty cells).
    const long long frame = ParseInteger(f[0], name, line_no, "frame", 0, 1'000'000'000);
    if (last_frame >= 0 && frame != last_frame + 1)
      throw InputError(name, line_no,
                       "frame " + std::to_string(frame) + " follows frame " +
                           std::to_string(last_frame) +
                           ": rows must be consecutive frames (a missing frame is a row of "
                           "empty cells)");
    last_frame = frame;
    times.push_back(ParseNumber(f[1], name, line_no, "time_s"));
    if (times.size() > 1 && !(times.back() > times[times.size() - 2]))
      throw InputError(name, line_no, "time_s does not increase from the row before");
    std::vector<double> row(3 * seq.labels.size(), std::nan(""));
    for (int m = 0; m < seq.markers(); ++m) {
      const bool e0 = f[2 + 3 * m].empty(), e1 = f[3 + 3 * m].empty(), e2 = f[4 + 3 * m].empty();
      if (e0 && e1 && e2) continue;
      if (e0 || e1 || e2)
        throw InputError(name, line_no, "marker " + seq.labels[m] + " has only some of x/y/z");
      for (int k = 0; k < 3; ++k)
        row[3 * m + k] =
            ParseNumber(f[2 + 3 * m + k], name, line_no, std::string(head[2 + 3 * m + k]));
    }
    rows.push_back(std::move(row));
  }
  if (rows.size() < 2) throw InputError(name, 2, "need at least two rows to know the rate");
  const double dt = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
  if (!(dt > 0)) throw InputError(name, 2, "time_s does not increase");
  seq.rate_hz = std::round(1.0 / dt * 1e6) / 1e6;
  seq.first_frame = 0;
  SetPositions(seq, rows);
  return seq;
}

MarkerSequence ReadMarkerCsv(const std::filesystem::path& path) {
  return ParseMarkerCsv(ReadWholeFile(path.string()), path.string());
}

std::string SerializeMarkerCsv(const MarkerSequence& seq) {
  std::vector<std::vector<std::string>> rows{{"frame", "time_s"}};
  for (const auto& l : seq.labels)
    for (const char* axis : {"_x", "_y", "_z"}) rows[0].push_back(l + axis);
  for (int f = 0; f < seq.frames(); ++f) {
    std::vector<std::string> row{std::to_string(f), FormatMm(f / seq.rate_hz)};
    for (std::string& field : MarkerRowFields(seq, f)) row.push_back(std::move(field));
    rows.push_back(std::move(row));
  }
  return FormatCsv(rows);
}

void WriteMarkerCsv(const MarkerSequence& seq, const std::filesystem::path& path) {
  WriteFileAtomically(path, SerializeMarkerCsv(seq));
}

}  // namespace facestudy::mocap
