#pragma once
// Triangle meshes and blendshape models: a neutral mesh plus one named delta per shape
// (FACS Action Units, "AU01", "AU12L", ...), all of one topology.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::model {

struct TriangleMesh {
  // 3 x #V vertex positions, mm, in the model frame (x to the viewer's right, y up,
  // z out of the face towards the viewer; origin near the centre of the face).
  Eigen::Matrix3Xd vertices;
  // 3 x #F vertex indices per triangle, counter-clockwise seen from outside.
  Eigen::Matrix3Xi faces;
  // 2 x #T texture coordinates in [0,1] (may be empty), and 3 x #F indices into them
  // (empty when uvs is empty).
  Eigen::Matrix2Xd uvs;
  Eigen::Matrix3Xi face_uvs;
  // Named parts (OBJ groups: "face", "teeth", "eyeball_iris_left", ...): the names and,
  // per face, the index of its part (#F entries). Both empty when the mesh has none.
  std::vector<std::string> part_names;
  std::vector<int> face_parts;

  int vertex_count() const { return static_cast<int>(vertices.cols()); }
  int face_count() const { return static_cast<int>(faces.cols()); }
};

struct BlendshapeModel {
  TriangleMesh neutral;
  // Shape labels in the canonical form of CanonicalAuLabel ("AU01", "AU12L"), sorted.
  std::vector<std::string> labels;
  // One 3 x #V delta (shape minus neutral, mm) per label.
  std::vector<Eigen::Matrix3Xd> deltas;
  // The lids' shapes for the gaze, which are not Action Units and never enter the solve:
  // labels in the form of CanonicalLookLabel ("eyeLookDown_L", the actor's left eye),
  // sorted, and one 3 x #V delta (mm) each, the pose at a look of kLookShapeDeg
  // (retarget/eye_gaze.h). Empty for a model without them.
  std::vector<std::string> look_labels;
  std::vector<Eigen::Matrix3Xd> look_deltas;
  // Colour texture: where it came from (a texture.png, or "model.glb: image 0"), and its
  // PNG bytes; both empty when the model has none.
  std::filesystem::path texture;
  std::string texture_png;
  // What the reader left out or found odd (one line each): the report of reading it.
  std::vector<std::string> warnings;

  int shape_count() const { return static_cast<int>(labels.size()); }
  // Index of `label` (any spelling CanonicalAuLabel accepts), or -1.
  int Find(const std::string& label) const;
};

// "AU1", "au01", "AU12l" -> "AU01", "AU01", "AU12L"; returns "" when `name` is not an AU
// label (AU followed by 1-2 digits and an optional L or R side).
std::string CanonicalAuLabel(const std::string& name);

// The eight look shapes, by ICT-FaceKit's names: eyeLook{Down,In,Out,Up}_{L,R}.
// "eyeLookDown_L", "eyelookdown_l", ARKit's "eyeLookDownLeft" -> "eyeLookDown_L"; "" for
// any other name. L is the actor's own left eye (ICT's and ARKit's convention).
std::string CanonicalLookLabel(const std::string& name);

// Area-weighted vertex normals of a triangle mesh. Inputs: vertices 3 x V (any unit),
// faces 3 x F (vertex indices, counter-clockwise seen from outside). Output: 3 x V unit
// normals (+z for a vertex in no face or only in degenerate ones).
Eigen::Matrix3Xf VertexNormals(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& faces);

}  // namespace facestudy::model
