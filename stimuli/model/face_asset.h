#pragma once
// The face asset: a morphable head of one topology (neutral, named expression shapes,
// identity components), stored compactly in our own little-endian binary ("FSFACE01").
// The built-in one is converted from ICT-FaceKit (stimuli/assets/ict_face/PROVENANCE.md)
// by ConvertFaceXModel and embedded in the program.
//
// File layout (all integers uint32 little-endian unless noted, floats IEEE float32):
//   "FSFACE01", version (= 1), V, T, F, part count P, shape count S, identity count I,
//   landmark count L
//   P parts:      name (uint8 length + bytes), first face, face count (faces sorted by part)
//   neutral:      3 x V floats, mm, vertex-major (x0 y0 z0 x1 ...)
//   uvs:          2 x T floats
//   faces:        3 x F vertex indices, then 3 x F uv indices (counter-clockwise)
//   landmarks:    L vertex indices (the Multi-PIE 68 points of ICT's README)
//   S shapes, then I identity components, each a sparse delta:
//                 name, N, scale (float, mm per unit), N vertex indices (ascending),
//                 3 x N int16 (x y z per vertex; delta = value x scale, mm)
// Frame: ICT's own, in millimetres: x to the actor's left (the viewer's right), y up,
// z out of the face; origin about the centre of the head.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace facestudy::model {

struct FacePart {
  std::string name;  // "face", "head_neck", "mouth_socket", "teeth", "eyeball_left", ...
  int first_face = 0, face_count = 0;
};

struct SparseDelta {
  std::string name;               // "mouthSmile_L", "identity000"
  std::vector<int> vertices;      // N ascending vertex indices
  Eigen::Matrix3Xf displacement;  // 3 x N, mm
  // Adds weight x this delta to `positions` (3 x V, mm).
  void AddTo(Eigen::Matrix3Xf& positions, float weight) const;
};

struct FaceAsset {
  Eigen::Matrix3Xf neutral;     // 3 x V, mm
  Eigen::Matrix2Xf uvs;         // 2 x T in [0, 1]
  Eigen::Matrix3Xi faces;       // 3 x F vertex indices
  Eigen::Matrix3Xi face_uvs;    // 3 x F uv indices
  std::vector<FacePart> parts;  // in face order, covering all F faces
  std::vector<int> landmarks;   // Multi-PIE 68 vertex indices
  std::vector<SparseDelta> shapes, identities;

  int vertex_count() const { return static_cast<int>(neutral.cols()); }
  const SparseDelta* FindShape(const std::string& name) const;
  const FacePart* FindPart(const std::string& name) const;
};

// The bytes of the file format above. Deltas are quantised to int16 with a per-shape
// scale (max |d| / 32767), so a round trip changes a delta by at most scale / 2.
std::string SerializeFaceAsset(const FaceAsset& asset);

// Parses the bytes. Throws InputError(name, 0, problem, "byte N") for a wrong magic or
// version, a truncated file, or an index out of range.
FaceAsset ParseFaceAsset(const std::string& bytes, const std::string& name);

}  // namespace facestudy::model
