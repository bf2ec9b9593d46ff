#pragma once
// Pictures of a stimulus set and what its renderer needs from the scan model: the contact
// sheet and filmstrip grids (PNG), the model's texture as RGBA and its UVs per vertex.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "stimuli/model/mesh.h"

namespace facestudy::stimulus_set {

struct Texture {
  std::vector<uint8_t> rgba;  // width x height x 4, rows top-down
  int width = 1, height = 1;
};

// The scan model's texture (PNG, read with stb_image), or one skin-coloured texel when
// the model has none. Throws InputError for a texture that is not a readable image.
Texture LoadTexture(const model::BlendshapeModel& m);

// Per-vertex UVs (2 x V): the first UV each vertex is used with; (0.5, 0.5) without UVs.
Eigen::Matrix2Xf VertexUvs(const model::TriangleMesh& m);

// A grid of RGB images (each w x h x 3 bytes, rows top-down), `columns` wide, each shrunk
// by `scale_down` (box filter) with its caption below, as PNG bytes (cairo).
std::string ImageGridPng(const std::vector<std::vector<uint8_t>>& images,
                         const std::vector<std::string>& captions, int w, int h, int columns,
                         int scale_down);

}  // namespace facestudy::stimulus_set
