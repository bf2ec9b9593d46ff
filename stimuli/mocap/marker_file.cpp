#include "stimuli/mocap/marker_file.h"

#include <algorithm>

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

}  // namespace facestudy::mocap
