#pragma once
// Reading and writing marker files by extension: .c3d, .trc, .csv (case-insensitive).

#include <filesystem>
#include <string>
#include <vector>

#include "stimuli/mocap/marker_sequence.h"

namespace facestudy::mocap {

enum class MarkerFormat { kC3d, kTrc, kCsv };

// The format named by the extension of `path`; throws InputError for any other.
MarkerFormat MarkerFormatOf(const std::filesystem::path& path);

// Reads any supported marker file into mm; the reader's warnings are the result's.
MarkerSequence ReadMarkerFile(const std::filesystem::path& path);

// Writes `seq` in the format named by the extension of `path`, atomically.
void WriteMarkerFile(const MarkerSequence& seq, const std::filesystem::path& path);

// `convert IN OUT` of marker data between C3D, TRC and marker CSV (in mm).
struct MarkerConversion {
  std::filesystem::path out;  // the file written
  int markers = 0, frames = 0;
  double rate_hz = 0;                 // frames per second
  long missing = 0;                   // missing samples (CountMissing)
  std::vector<std::string> warnings;  // the reader's, one line each without the file name
  // "<out>: 38 markers x 528 frames at 120 Hz, 0 missing samples"
  std::string BriefReport() const;
};

// Reads `in` first, so that a broken input is reported before a bad output name; then
// throws InputError(out) unless `out` names a marker format (MarkerFormatOf), and writes
// it atomically. Throws the readers' InputError for a broken input.
MarkerConversion ConvertMarkerFile(const std::filesystem::path& in,
                                   const std::filesystem::path& out);

}  // namespace facestudy::mocap
