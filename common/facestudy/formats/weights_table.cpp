#include "facestudy/formats/weights_table.h"

#include <cmath>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/number_text.h"

namespace facestudy::formats {

std::string FormatWeightsCsv(const WeightsTable& t) {
  std::vector<std::vector<std::string>> rows;
  rows.reserve(t.weights.size() + 1);
  rows.push_back({"frame", "time_s"});
  rows[0].insert(rows[0].end(), t.labels.begin(), t.labels.end());
  rows[0].push_back("residual_mm");
  for (size_t f = 0; f < t.weights.size(); ++f) {
    std::vector<std::string> row{std::to_string(f),
                                 NumberText("%.6f", static_cast<double>(f) / t.rate_hz)};
    for (double w : t.weights[f]) row.push_back(NumberText("%.6f", w));
    const double res = f < t.residual_mm.size() ? t.residual_mm[f] : NAN;
    row.push_back(std::isfinite(res) ? NumberText("%.4f", res) : "");  // none: an empty field
    rows.push_back(std::move(row));
  }
  return FormatCsv(rows);
}

void WriteWeightsCsv(const WeightsTable& t, const std::filesystem::path& path) {
  WriteFileAtomically(path, FormatWeightsCsv(t));
}

WeightsTable ReadWeightsCsv(const std::filesystem::path& path, double rate_hz) {
  const CsvTable c = ReadCsvTable(path);
  c.Require({"frame", "time_s"});
  WeightsTable t;
  const int residual = c.Column("residual_mm");
  std::vector<int> columns;
  for (size_t k = 0; k < c.header.size(); ++k) {
    const std::string& h = c.header[k];
    if (h == "frame" || h == "time_s" || h == "residual_mm") continue;
    t.labels.push_back(h);
    columns.push_back(static_cast<int>(k));
  }
  if (t.labels.empty())
    throw InputError(c.file, 1, "has no weight columns beside frame and time_s");
  const int frame = c.Column("frame"), time = c.Column("time_s");
  for (size_t i = 0; i < c.rows.size(); ++i) {
    const auto& r = c.rows[i];
    const double f = CsvNumber(r[static_cast<size_t>(frame)], c, i, "frame");
    if (f != static_cast<double>(i))
      throw InputError(c.file, c.lines[i],
                       "frame " + r[static_cast<size_t>(frame)] + " where frame " +
                           std::to_string(i) + " belongs");
    std::vector<double> w;
    for (size_t k = 0; k < columns.size(); ++k)
      w.push_back(CsvNumber(r[static_cast<size_t>(columns[k])], c, i, t.labels[k]));
    t.weights.push_back(std::move(w));
    t.time_s.push_back(CsvNumber(r[static_cast<size_t>(time)], c, i, "time_s"));
    t.residual_mm.push_back(
        residual < 0 ? NAN
                     : CsvNumber(r[static_cast<size_t>(residual)], c, i, "residual_mm", true));
  }
  if (rate_hz > 0) {
    t.rate_hz = rate_hz;
  } else if (c.rows.size() >= 2) {
    const double dt = CsvNumber(c.rows[1][static_cast<size_t>(time)], c, 1, "time_s") -
                      CsvNumber(c.rows[0][static_cast<size_t>(time)], c, 0, "time_s");
    if (!(dt > 0)) throw InputError(c.file, c.lines[1], "time_s does not increase");
    t.rate_hz = 1 / dt;
  } else {
    throw InputError(c.file, 1, "has fewer than two frames, and no frame rate was given");
  }
  return t;
}

std::filesystem::path HeadPosePathFor(const std::filesystem::path& weights) {
  std::filesystem::path p = weights;
  p.replace_filename(weights.stem().string() + "_head_pose.csv");
  return p;
}

std::string FormatHeadPoseCsv(const HeadPoseTable& t) {
  std::vector<std::vector<std::string>> rows{
      {"frame", "time_s", "qw", "qx", "qy", "qz", "tx_mm", "ty_mm", "tz_mm"}};
  for (size_t f = 0; f < t.poses.size(); ++f) {
    const auto& p = t.poses[f];
    std::vector<std::string> row{std::to_string(f),
                                 NumberText("%.6f", static_cast<double>(f) / t.rate_hz)};
    for (int i = 0; i < 4; ++i) row.push_back(NumberText("%.8f", p[static_cast<size_t>(i)]));
    for (int i = 4; i < 7; ++i) row.push_back(NumberText("%.4f", p[static_cast<size_t>(i)]));
    rows.push_back(std::move(row));
  }
  return FormatCsv(rows);
}

void WriteHeadPoseCsv(const HeadPoseTable& t, const std::filesystem::path& path) {
  WriteFileAtomically(path, FormatHeadPoseCsv(t));
}

}  // namespace facestudy::formats
