#pragma once
// Marker CSV: `frame,time_s,<label>_x,<label>_y,<label>_z,...`, one row per frame,
// millimetres, empty cells for missing samples, `frame` counting from 0 and
// time_s = frame / rate. The simplest format for hand-made or spreadsheet data.

#include <filesystem>
#include <string>

#include "stimuli/mocap/marker_sequence.h"

namespace facestudy::mocap {

// Parses marker CSV; the rate comes from the time_s column (at least two rows).
// Throws InputError(name, line, problem) for a bad header, short row, bad number, or a
// frame number that is not the row before's plus one.
MarkerSequence ParseMarkerCsv(const std::string& text, const std::string& name);
MarkerSequence ReadMarkerCsv(const std::filesystem::path& path);

// The marker CSV of `seq` (FormatCsv: a label holding a comma or a quote is quoted;
// ParseMarkerCsv reads unquoted fields only).
std::string SerializeMarkerCsv(const MarkerSequence& seq);
void WriteMarkerCsv(const MarkerSequence& seq, const std::filesystem::path& path);

}  // namespace facestudy::mocap
