#pragma once
// `--model PATH`: a face from elsewhere, as an OBJ folder or a glTF 2.0 file, made into
// the AU blendshape model the stimuli need.
//
// A glTF's morph targets are mapped through the FACS table (facs_table.h):
// - a target named by an AU label ("AU12", "au12L") is that AU's shape as it is;
// - targets with ARKit names ("mouthSmileLeft", "jawOpen") or ICT names ("mouthSmile_L")
//   build every table entry whose shapes are all present (AU12 = mouthSmile_L +
//   mouthSmile_R); an ARKit bilateral shape ("cheekPuff", "browInnerUp") stands for the
//   pair of sided ICT shapes in a bilateral entry;
// - a prefix up to the last '.' or ':' is ignored ("Face.jawOpen", "blendShape1:jawOpen",
//   as Maya and some exporters write them).
// An AU given by label wins over the same AU built from ARKit names. Targets named as the
// eight look shapes ("eyeLookDownLeft", "eyeLookDown_L") become the model's look shapes,
// which let the lids follow the eyes (mesh.h, retarget/eye_gaze.h).

#include <filesystem>
#include <string>
#include <vector>

#include "stimuli/model/mesh.h"
#include "stimuli/model/obj.h"

namespace facestudy::actors {

// The AU model of named shapes: `deltas` (3 x V each, in the unit of `neutral`) named by
// `names`. Throws InputError(source) when no name maps to an AU, listing them, or when two
// targets carry one AU label. Names that map to nothing, and ARKit shapes that no AU uses,
// are listed in the result's `warnings`.
model::BlendshapeModel AuModelFromNamedShapes(const model::TriangleMesh& neutral,
                                              const std::vector<std::string>& names,
                                              const std::vector<Eigen::Matrix3Xd>& deltas,
                                              const std::string& source);

// Reads `path`: an OBJ folder in `obj_units`, or a .glb / .gltf file (metres by the glTF
// specification), in millimetres, with the plausibility check of ToMillimetres.
// The reader's warnings are the result's `warnings`.
model::BlendshapeModel ReadFaceModel(const std::filesystem::path& path,
                                     model::LengthUnit obj_units);

// The AU labels (canonical, sorted) of the model at `path`, without the cost of reading an
// OBJ folder's meshes.
std::vector<std::string> FaceModelLabels(const std::filesystem::path& path);

}  // namespace facestudy::actors
