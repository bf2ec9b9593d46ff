#pragma once
// C3D reader and writer (https://www.c3d.org/ file format, 512-byte blocks).
//
// Reads: Intel (84), DEC/VAX (85) and MIPS/SGI big-endian (86) processor types; float and
// scaled int16 point data; POINT:LABELS plus LABELS2, LABELS3...; samples with a negative
// residual word as missing; analog data skipped (never decoded). When the header and the
// parameters disagree, or the file holds fewer frames than it declares, the reader follows
// what the file really holds and records a warning.
// Writes: one parameter block set (POINT, ANALOG with no channels, TRIAL, MANUFACTURER),
// Intel by default (DEC and MIPS on request, for tests), float or int16 data.
// Not implemented: decoding analog channels, events, writing more than 65535 frames in the
// header (TRIAL:ACTUAL_END_FIELD carries the count then).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "stimuli/mocap/marker_sequence.h"

namespace facestudy::mocap {

enum class C3dProcessor { kIntel = 84, kDec = 85, kMips = 86 };

// What a C3D file held beyond the marker trajectories; filled by ReadC3d.
struct C3dInfo {
  C3dProcessor processor = C3dProcessor::kIntel;
  bool float_data = true;    // false: scaled int16
  double scale = 1.0;        // POINT:SCALE (int16 data: mm per unit before unit conversion)
  std::string units = "mm";  // POINT:UNITS as written in the file
  int analog_channels = 0;   // ANALOG:USED
  int analog_samples_per_frame = 0;
  int declared_frames = 0;            // what the header/parameters claim
  std::vector<std::string> warnings;  // one line each, without the file name
};

// Reads a C3D file into millimetres. Throws InputError("<path>", 0, problem, place) on a
// file that cannot be read as C3D (wrong magic byte, truncated header or parameters,
// fewer labels than points, an unsupported point format).
MarkerSequence ReadC3d(const std::filesystem::path& path, C3dInfo* info = nullptr);

// As ReadC3d, from bytes in memory; `name` is used in error messages.
MarkerSequence ParseC3d(std::string_view bytes, const std::string& name, C3dInfo* info = nullptr);

struct C3dWriteOptions {
  C3dProcessor processor = C3dProcessor::kIntel;
  bool float_data = true;
  // int16 data only: mm per stored unit; 0 picks max|coordinate| / 32000.
  double int16_scale = 0.0;
};

// The bytes of a C3D file holding `seq` (positions in mm, missing samples written with
// residual -1 and zero coordinates).
std::string SerializeC3d(const MarkerSequence& seq, const C3dWriteOptions& options = {});

// Writes SerializeC3d(seq) to `path` atomically.
void WriteC3d(const MarkerSequence& seq, const std::filesystem::path& path,
              const C3dWriteOptions& options = {});

}  // namespace facestudy::mocap
