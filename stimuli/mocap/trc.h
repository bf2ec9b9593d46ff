#pragma once
// TRC reader and writer: the tab-separated marker format of Motion Analysis and OpenSim
// (PathFileType 4, "(X/Y/Z)"). Missing samples are empty fields. Units mm or m (read
// into mm). Not implemented: the older space-separated variants without a header line.

#include <filesystem>
#include <string>
#include <vector>

#include "stimuli/mocap/marker_sequence.h"

namespace facestudy::mocap {

// Reads a TRC file into millimetres. Throws InputError(path, line, problem) for a header
// that is not TRC, a row with too few fields, a NaN or unparsable coordinate.
// Warnings (NumFrames disagreeing with the rows present, ...) are the result's `warnings`.
MarkerSequence ReadTrc(const std::filesystem::path& path);

// Parses TRC text; `name` is used in errors.
MarkerSequence ParseTrc(const std::string& text, const std::string& name);

// TRC text for `seq` (mm, 6 decimals, frame numbers from seq.first_frame).
std::string SerializeTrc(const MarkerSequence& seq, const std::string& file_name);

// Writes SerializeTrc atomically.
void WriteTrc(const MarkerSequence& seq, const std::filesystem::path& path);

}  // namespace facestudy::mocap
