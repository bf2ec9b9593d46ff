#include "facestudy/formats/weights_table.h"

#include <cmath>
#include <cstdio>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"

namespace facestudy::formats {

std::string FormatWeightsCsv(const WeightsTable& t) {
  std::string o = "frame,time_s";
  for (const auto& l : t.labels) o += "," + l;
  o += ",residual_mm\n";
  char buf[64];
  for (size_t f = 0; f < t.weights.size(); ++f) {
    std::snprintf(buf, sizeof buf, "%ld,%.6f", static_cast<long>(f),
                  static_cast<double>(f) / t.rate_hz);
    o += buf;
    for (double w : t.weights[f]) {
      std::snprintf(buf, sizeof buf, ",%.6f", w);
      o += buf;
    }
    const double res = f < t.residual_mm.size() ? t.residual_mm[f] : NAN;
    if (std::isfinite(res)) {
      std::snprintf(buf, sizeof buf, ",%.4f\n", res);
      o += buf;
    } else {
      o += ",\n";  // no residual: an empty field
    }
  }
  return o;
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
  std::string o = "frame,time_s,qw,qx,qy,qz,tx_mm,ty_mm,tz_mm\n";
  char buf[256];
  for (size_t f = 0; f < t.poses.size(); ++f) {
    const auto& p = t.poses[f];
    std::snprintf(buf, sizeof buf, "%zu,%.6f,%.8f,%.8f,%.8f,%.8f,%.4f,%.4f,%.4f\n", f,
                  static_cast<double>(f) / t.rate_hz, p[0], p[1], p[2], p[3], p[4], p[5], p[6]);
    o += buf;
  }
  return o;
}

void WriteHeadPoseCsv(const HeadPoseTable& t, const std::filesystem::path& path) {
  WriteFileAtomically(path, FormatHeadPoseCsv(t));
}

}  // namespace facestudy::formats
