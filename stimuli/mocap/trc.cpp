#include "stimuli/mocap/trc.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/text_fields.h"
#include "facestudy/common/units.h"

namespace facestudy::mocap {

namespace {
std::string Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return std::string(s);
}
// Lines 2-3: the keys and values of the TRC header.
struct TrcHeader {
  double rate_hz = 0, to_mm = 1;  // DataRate; Units as a factor to mm
  int declared_frames = -1, declared_markers = -1;
};

TrcHeader ReadTrcHeader(const std::vector<std::string_view>& lines, const std::string& name) {
  const auto keys = SplitFields(lines[1], '\t');
  const auto vals = SplitFields(lines[2], '\t');
  double rate = 0.0;
  int declared_frames = -1, declared_markers = -1;
  std::string units = "mm";
  for (size_t i = 0; i < keys.size() && i < vals.size(); ++i) {
    const std::string k = Trim(keys[i]);
    if (k == "DataRate")
      rate = ParseNumber(vals[i], name, 3, "DataRate");
    else if (k == "NumFrames")
      declared_frames = static_cast<int>(ParseInteger(vals[i], name, 3, "NumFrames", 0, 1 << 30));
    else if (k == "NumMarkers")
      declared_markers = static_cast<int>(ParseInteger(vals[i], name, 3, "NumMarkers", 0, 1 << 20));
    else if (k == "Units")
      units = Trim(vals[i]);
  }
  if (!(rate > 0)) throw InputError(name, 3, "DataRate missing or not positive");
  const std::optional<LengthUnit> unit = ParseLengthUnit(units);
  if (!unit)
    throw InputError(name, 3,
                     "unknown Units '" + units + "' (" + std::string(kLengthUnitChoices) + ")");
  return {rate, MillimetresPer(*unit), declared_frames, declared_markers};
}
}  // namespace

MarkerSequence ParseTrc(const std::string& text, const std::string& name) {
  const auto lines = SplitLines(text);
  if (lines.size() < 5 || lines[0].substr(0, 12) != "PathFileType")
    throw InputError(name, 1, "not a TRC file (expected a 'PathFileType' first line)");
  const TrcHeader h = ReadTrcHeader(lines, name);
  const int declared_frames = h.declared_frames, declared_markers = h.declared_markers;
  const double rate = h.rate_hz, to_mm = h.to_mm;

  // Line 4: Frame#, Time, then each label followed by two empty fields.
  const auto head = SplitFields(lines[3], '\t');
  if (head.size() < 2 || Trim(head[0]) != "Frame#")
    throw InputError(name, 4, "expected 'Frame#<tab>Time<tab><labels>'");
  MarkerSequence seq;
  seq.rate_hz = rate;
  for (size_t i = 2; i < head.size(); ++i) {
    const std::string l = Trim(head[i]);
    if (!l.empty()) seq.labels.push_back(l);
  }
  for (size_t i = 0; i < seq.labels.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (seq.labels[i] == seq.labels[j])
        throw InputError(name, 4, "marker label '" + seq.labels[i] + "' appears twice");
  if (declared_markers >= 0 && declared_markers != seq.markers())
    throw InputError(name, 4,
                     "NumMarkers is " + std::to_string(declared_markers) + " but " +
                         std::to_string(seq.markers()) + " labels are given");
  const size_t fields = 2 + 3 * static_cast<size_t>(seq.markers());

  std::vector<std::vector<double>> rows;
  int first_frame = 1;
  for (size_t li = 5; li < lines.size(); ++li) {
    const int line_no = static_cast<int>(li) + 1;
    const std::string_view line = lines[li];
    if (Trim(line).empty()) continue;
    auto f = SplitFields(line, '\t');
    while (f.size() > fields && Trim(f.back()).empty()) f.pop_back();
    if (f.size() != fields)
      throw InputError(
          name, line_no,
          "row has " + std::to_string(f.size()) + " fields, expected " + std::to_string(fields));
    const int frame_no =
        static_cast<int>(ParseInteger(f[0], name, line_no, "Frame#", -(1 << 30), 1 << 30));
    if (rows.empty()) first_frame = frame_no;
    std::vector<double> row(3 * static_cast<size_t>(seq.markers()), std::nan(""));
    for (int m = 0; m < seq.markers(); ++m) {
      const std::string_view x = f[2 + 3 * m], y = f[3 + 3 * m], z = f[4 + 3 * m];
      const bool ex = Trim(x).empty(), ey = Trim(y).empty(), ez = Trim(z).empty();
      if (ex && ey && ez) continue;
      if (ex || ey || ez)
        throw InputError(name, line_no, "marker " + seq.labels[m] + " has only some of X/Y/Z");
      const std::string what = "marker " + seq.labels[m] + " coordinate";
      row[3 * m] = ParseNumber(x, name, line_no, what) * to_mm;
      row[3 * m + 1] = ParseNumber(y, name, line_no, what) * to_mm;
      row[3 * m + 2] = ParseNumber(z, name, line_no, what) * to_mm;
    }
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InputError(name, 0, "has no frames (a header without data rows)");
  if (declared_frames >= 0 && declared_frames != static_cast<int>(rows.size()))
    seq.warnings.push_back("NumFrames is " + std::to_string(declared_frames) + " but " +
                           std::to_string(rows.size()) + " rows are present; reading the rows");
  seq.first_frame = first_frame;
  SetPositions(seq, rows);
  return seq;
}

MarkerSequence ReadTrc(const std::filesystem::path& path) {
  return ParseTrc(ReadWholeFile(path.string()), path.string());
}

std::string SerializeTrc(const MarkerSequence& seq, const std::string& file_name) {
  std::ostringstream o;
  const int frames = seq.frames();
  o << "PathFileType\t4\t(X/Y/Z)\t" << file_name << "\n";
  o << "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigN"
       "umFrames\n";
  o << FormatMm(seq.rate_hz) << "\t" << FormatMm(seq.rate_hz) << "\t" << frames << "\t"
    << seq.markers() << "\tmm\t" << FormatMm(seq.rate_hz) << "\t" << seq.first_frame << "\t"
    << frames << "\n";
  o << "Frame#\tTime";
  for (const auto& l : seq.labels) o << "\t" << l << "\t\t";
  o << "\n\t";
  for (int m = 1; m <= seq.markers(); ++m) o << "\tX" << m << "\tY" << m << "\tZ" << m;
  o << "\n\n";
  for (int f = 0; f < frames; ++f) {
    o << seq.first_frame + f << "\t" << FormatMm(f / seq.rate_hz) << MarkerRowText(seq, f, '\t')
      << "\n";
  }
  return o.str();
}

void WriteTrc(const MarkerSequence& seq, const std::filesystem::path& path) {
  WriteFileAtomically(path, SerializeTrc(seq, path.filename().string()));
}

}  // namespace facestudy::mocap
