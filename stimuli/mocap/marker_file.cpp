#include "stimuli/mocap/marker_file.h"

#include <algorithm>
#include <cstdio>

#include "facestudy/common/ascii.h"
#include "facestudy/common/input_error.h"
#include "stimuli/mocap/c3d.h"
#include "stimuli/mocap/marker_csv.h"
#include "stimuli/mocap/trc.h"

namespace facestudy::mocap {

MarkerFormat MarkerFormatOf(const std::filesystem::path& path) {
  const std::string ext = LowerExtension(path);
  if (ext == ".c3d") return MarkerFormat::kC3d;
  if (ext == ".trc") return MarkerFormat::kTrc;
  if (ext == ".csv") return MarkerFormat::kCsv;
  throw InputError(path.string(), 0,
                   "unknown marker file extension '" + ext + "' (use .c3d, .trc or .csv)");
}

MarkerSequence ReadMarkerFile(const std::filesystem::path& path) {
  switch (MarkerFormatOf(path)) {
    case MarkerFormat::kC3d: {
      return ReadC3d(path);
    }
    case MarkerFormat::kTrc:
      return ReadTrc(path);
    case MarkerFormat::kCsv:
      return ReadMarkerCsv(path);
  }
  return {};
}

void WriteMarkerFile(const MarkerSequence& seq, const std::filesystem::path& path) {
  switch (MarkerFormatOf(path)) {
    case MarkerFormat::kC3d:
      WriteC3d(seq, path);
      break;
    case MarkerFormat::kTrc:
      WriteTrc(seq, path);
      break;
    case MarkerFormat::kCsv:
      WriteMarkerCsv(seq, path);
      break;
  }
}

std::string MarkerConversion::BriefReport() const {
  char b[128];
  std::snprintf(b, sizeof b, ": %d markers x %d frames at %g Hz, %ld missing samples", markers,
                frames, rate_hz, missing);
  return out.string() + b;
}

MarkerConversion ConvertMarkerFile(const std::filesystem::path& in,
                                   const std::filesystem::path& out) {
  const MarkerSequence seq = ReadMarkerFile(in);
  MarkerFormatOf(out);  // the input is judged first, then the output's name
  WriteMarkerFile(seq, out);
  MarkerConversion c;
  c.out = out;
  c.markers = seq.markers(), c.frames = seq.frames();
  c.rate_hz = seq.rate_hz;
  c.missing = CountMissing(seq);
  c.warnings = seq.warnings;
  return c;
}

}  // namespace facestudy::mocap
