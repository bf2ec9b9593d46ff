#pragma once
// A morphable face from a glTF 2.0 file (.glb or .gltf): the mesh with morph targets, as
// Blender, ARKit tools, MetaHuman pipelines and facestudy's own `gltf/*.glb` write it.
//
// What is read:
// - the mesh with the most morph targets (another mesh with targets gets a warning),
//   all its triangle primitives joined, each primitive a part named by its material;
// - target names from mesh.extras.targetNames (the common convention), else from the
//   first primitive's extras;
// - the world transform of the first node that uses the mesh, applied to the positions
//   and (its linear part) to the deltas;
// - TEXCOORD_0, and the base colour texture when it is a PNG.
// glTF splits vertices at UV seams; vertices with the same position and the same delta
// in every target are joined again, so that normals are smooth across seams, while
// vertices that only touch in the neutral (closed lips) stay apart.

#include <filesystem>
#include <string>
#include <vector>

#include "stimuli/model/mesh.h"

namespace facestudy::model {

struct GltfMorphMesh {
  TriangleMesh neutral;                   // metres (glTF's unit), the scene frame (y up)
  std::vector<std::string> target_names;  // one per delta, as written
  std::vector<Eigen::Matrix3Xd> deltas;   // 3 x V each, metres
  std::string texture_png;                // PNG bytes, empty when there is none
  std::vector<std::string> warnings;      // the report of reading it, one line each
};

// True for a path ending in .glb or .gltf (any case).
bool IsGltfPath(const std::filesystem::path& path);

// Reads `path`. Throws InputError(path, 0, problem, place) for a broken file, no mesh with
// morph targets, unnamed targets, a target whose vertex count differs from its
// primitive's positions, or primitives that are not triangles.
GltfMorphMesh ReadGltfMorphMesh(const std::filesystem::path& path);

}  // namespace facestudy::model
