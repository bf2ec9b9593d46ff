#pragma once
// What an input of the actors holds, for `facestudy inspect`: a face model (an OBJ folder
// or a glTF face) with its AU shapes, and the one choice of which reader a path goes to
// (a face model, a blendshape capture or a marker file).

#include <string>

#include "stimuli/capture/capture_take.h"
#include "stimuli/mocap/marker_inspect.h"

namespace facestudy::actors {

// A face model: an OBJ folder read as model::ReadObjFolder (in mm, as written) or a .glb /
// .gltf file read as ReadFaceModel in metres (shown in mm): folder (the path), format
// ("obj-folder" or "gltf"), vertices, triangles, uvs (present or not), texture (its file
// name, "" when none), bounding_box_mm (min and max x, y, z of the neutral, mm), shapes and
// look_shapes (label and max_displacement_mm: the largest vertex displacement, mm) and the
// reader's warnings. Throws the readers' InputErrors.
mocap::InspectReport InspectFaceModel(const std::string& path);

// The inspection of `path`: InspectFaceModel for a folder or a glTF path, else
// capture::InspectCapture (with `capture`) for what reads as a capture
// (capture::ReadsAsCapture with capture.format), else mocap::InspectMarkerFile. Throws
// InputError(path, 0, "does not exist") for a path that does not, and refuses what is
// neither a folder nor a regular file (a pipe would block for ever) before reading it.
mocap::InspectReport InspectInput(const std::string& path, const capture::CaptureOptions& capture);

}  // namespace facestudy::actors
