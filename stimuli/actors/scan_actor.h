#pragma once
// The virtual scan actor: a dense textured face mesh (about 4,000 vertices, forehead to
// chin and ear to ear, closed eyelids over empty sockets, no eyeballs or mouth interior,
// a lip parting line) with one blendshape per basic facial action, labelled by FACS.

#include <cstdint>
#include <string>
#include <vector>

#include "stimuli/actors/face_shape.h"
#include "stimuli/model/mesh.h"

namespace facestudy::actors {

struct ScanActor {
  Identity identity;
  model::BlendshapeModel model;  // neutral + one delta per label of ScanActorLabels()
  std::string texture_png;       // 512 x 512 RGBA PNG bytes; alpha fades the mesh border
};

// The 38 shapes of the scan actor: 20 bilateral AUs (1, 2, 4, 5, 6, 7, 9, 10, 12, 14, 15,
// 16, 17, 20, 23, 24, 25, 26, 27, 45) and L/R variants of 2, 6, 7, 10, 12, 14, 15, 20, 45.
std::vector<std::string> ScanActorLabels();

// Builds the scan actor; `seed` varies the skin texture only.
ScanActor MakeScanActor(uint64_t seed);

}  // namespace facestudy::actors
