#pragma once
// What an input file of the stimuli holds, for `facestudy inspect`: here a marker file
// (C3D, TRC, marker CSV) with its rate, frames, units, labels and gaps; captures
// (stimuli/capture/capture_inspect.h) and face models (stimuli/actors/input_inspect.h)
// give the same report.

#include <string>

namespace facestudy::mocap {

// One file's inspection in two spellings of the same facts.
struct InspectReport {
  std::string text;  // for people: "<file>: <kind>" then "  name       value" lines, each
                     // ending in a line break
  std::string json;  // machine-readable: one JSON object (keys sorted), indented by 2,
                     // ending in a line break
};

// A marker file read as ReadC3d or ReadMarkerFile do (positions in mm): file, format (the
// extension without its dot), units as written, rate_hz, frames, first_frame, duration_s
// (frames / rate_hz), markers and labels, missing samples and gaps (count, longest in
// frames, per marker with gaps), the reader's warnings, and for C3D the processor, point
// format, scale and analog channels. Throws the readers' InputErrors.
InspectReport InspectMarkerFile(const std::string& path);

}  // namespace facestudy::mocap
