#pragma once
// Wavefront OBJ meshes (v, vt, f, g; polygons fanned into triangles; groups kept as the
// mesh's parts; normals ignored) and the OBJ-folder blendshape format: `neutral.obj` plus one OBJ
// per shape named by its AU label (`AU01.obj`, `AU12L.obj`), all of one topology, an optional
// `texture.png`, and optional look shapes for the lids (`eyeLookDown_L.obj`: mesh.h).

#include <filesystem>
#include <string>
#include <vector>

#include "facestudy/common/units.h"
#include "stimuli/model/mesh.h"

namespace facestudy::model {

// Parses OBJ text. Throws InputError(name, line, problem) for a bad number, an index
// out of range, or a face with fewer than three vertices.
TriangleMesh ParseObj(const std::string& text, const std::string& name);
TriangleMesh ReadObj(const std::filesystem::path& path);

// OBJ text: v (mm, 5 decimals), vt, f v/vt; `mtl` names a material library when not empty.
std::string SerializeObj(const TriangleMesh& mesh, const std::string& mtl = {});

// Reads an OBJ folder. Files that are not OBJ, or named neither as AUs nor as look shapes,
// and look shapes of another topology are skipped, each with a warning (the result's
// `warnings`). Throws InputError for a missing neutral.obj, an AU shape of another topology
// (naming the file and what differs), or a folder without AU shapes.
BlendshapeModel ReadObjFolder(const std::filesystem::path& folder);

// Writes neutral.obj, one <label>.obj per shape and per look shape (neutral + delta),
// neutral.mtl and, when `texture_png` is not empty, texture.png, into `folder` (which must
// exist).
void WriteObjFolder(const BlendshapeModel& model, const std::filesystem::path& folder,
                    const std::string& texture_png = {});

// The length unit of an OBJ folder: millimetres (facestudy's own), centimetres (ICT-FaceKit,
// Maya) or metres (Blender's default); the common one (facestudy/common/units.h).
using ::facestudy::LengthUnit;
using ::facestudy::MillimetresPer;

// Scales `model` (positions and deltas) from `unit` to millimetres, then checks that the
// neutral's width (x extent) is that of a head, 80 to 400 mm. Throws InputError(source)
// for an implausible width, naming the unit that would make it plausible: as a
// --model-units value, or, for a format whose unit is fixed (`unit_is_option` false:
// glTF's metres), as the unit the file was evidently written in.
void ToMillimetres(BlendshapeModel& model, LengthUnit unit, const std::string& source,
                   bool unit_is_option = true);

// AU labels (canonical, sorted) of the shapes in an OBJ folder, from the file names
// alone, without reading the meshes. Throws InputError when `dir` is not a folder.
std::vector<std::string> ObjFolderLabels(const std::filesystem::path& dir);

}  // namespace facestudy::model
