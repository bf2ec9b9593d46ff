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

}  // namespace facestudy::mocap
