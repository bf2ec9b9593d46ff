#pragma once
// The one-off converter from ICT-FaceKit's FaceXModel folder (USC ICT, MIT licence; OBJ
// files in centimetres) to the face asset (face_asset.h). What it keeps:
//   - the parts the stimuli need, by ICT's README ranges: face, head and neck, mouth
//     socket, both eye sockets, gums and tongue, teeth, sclera and iris of both eyes,
//     both eyelashes (lacrimal fluid, eye blend and eye occlusion meshes are dropped:
//     they need the Unreal shaders they were made for);
//   - polygons fanned into triangles, UVs as they are;
//   - all 53 expression shapes and the first `identities` identity components, as sparse
//     deltas against generic_neutral_mesh.obj (vertices that move less than 1 um are
//     left out);
//   - the Multi-PIE 68 landmark vertices of ICT's README.
// Coordinates are converted to millimetres (x 10). The output is a pure function of the
// input files: converting the same folder twice gives the same bytes.

#include <filesystem>
#include <string>
#include <vector>

#include "stimuli/model/face_asset.h"

namespace facestudy::model {

struct FaceXModelOptions {
  int identities = 12;  // identity000 ... identity<N-1>
};

// The 53 expression shape names of FaceXModel (ARKit names with _L / _R).
const std::vector<std::string>& FaceXModelExpressionNames();

// Converts `dir`. Throws InputError naming the missing or broken file for an incomplete
// folder (a missing OBJ, a vertex count other than 26,719, a bad number).
FaceAsset ConvertFaceXModel(const std::filesystem::path& dir, const FaceXModelOptions& options);

}  // namespace facestudy::model
