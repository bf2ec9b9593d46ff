#pragma once
// What a stimulus set draws of the scan model and from where: the faces kept (eyes or
// not; faces the texture makes fully transparent, such as the back of the head, are left
// out, which saves llvmpipe their vertex work), the render topology (subdivided or split
// at UV seams), and the camera that frames the face as the paper did.

#include <Eigen/Core>
#include <vector>

#include "stimuli/model/mesh.h"
#include "stimuli/model/render_topology.h"
#include "stimuli/render/offscreen_renderer.h"
#include "stimuli/stimulus_set/movie_jobs.h"
#include "stimuli/stimulus_set/pictures.h"
#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::stimulus_set {

// The share of the first frame the face covers (the paper: 50 %).
inline constexpr double kFaceCoverage = 0.5;

// #F flags: false for a face of an eyeball* or eyelashes* group under EyeGeometry::kNone
// (and kAuto, which the pipeline resolves first),
// and for a face whose texture alpha is 0 at its corners, edge midpoints and centre.
std::vector<bool> DrawnFaces(const model::TriangleMesh& mesh, EyeGeometry eyes,
                             const Texture& texture);

// The render topology of the drawn faces: Loop-subdivided when subdivision is 1, or -1
// and the mesh has under kSubdivideBelowVertices vertices; split at UV seams otherwise.
model::RenderTopology DrawnTopology(const model::TriangleMesh& mesh, EyeGeometry eyes,
                                    int subdivision, const Texture& texture);

// A camera (model frame, mm) on the axis of StimulusCamera() that shows `neutral` (3 x V,
// mm) centred and covering `coverage` of the frame (within 2 %): three renders, each
// moving the camera by the measured coverage and centroid of the face.
// Draws with `renderer` (whose mesh it sets to the scene's): one renderer, and one EGL
// display, per process at a time.
render::Camera FrameFace(const MovieScene& scene, const Eigen::Matrix3Xf& neutral, double coverage,
                         render::OffscreenRenderer& renderer);

}  // namespace facestudy::stimulus_set
