#pragma once
// What a blendshape capture (OpenFace, Live Link Face, blendshape CSV) holds, for
// `facestudy inspect`, in the report of stimuli/mocap/marker_inspect.h.

#include <string>

#include "stimuli/capture/capture_take.h"
#include "stimuli/mocap/marker_inspect.h"

namespace facestudy::capture {

// The capture at `path` read as ReadCaptureTake(path, options) does: file, format
// "capture", capture_format, rate_hz, frames, duration_s, the AU channels found and the
// AUs missing, the mapping, head rotation and translation (present or not), the gaze's
// frame ("head", "camera" or "none"), gaps (frames, filled, left, longest in frames), the
// columns used (a count) and ignored, and the reader's warnings. Throws its InputErrors.
mocap::InspectReport InspectCapture(const std::string& path, const CaptureOptions& options);

}  // namespace facestudy::capture
