#pragma once
// The virtual scan actor: one person of the ICT-FaceKit head (ict_head.h) with every
// Action Unit of the FACS table (facs_table.h) as a blendshape: face, ears, neck, mouth
// socket, gums and tongue, teeth, eye sockets, eyeballs and lashes, one topology of
// 25,959 vertices, with the parts as named groups (so that `stimuli --eyes none` can
// leave the eyeballs out, as the paper's scans had none), and a colour texture painted
// in its UV space (skin_albedo.h).

#include <cstdint>
#include <string>
#include <vector>

#include "stimuli/model/mesh.h"

namespace facestudy::actors {

struct ScanActor {
  model::BlendshapeModel model;  // neutral (mm, model frame) + one delta per label
  std::string texture_png;       // 2048 x 1024 RGBA PNG; alpha fades neck, scalp, back
};

// The labels of FacsTable(): 25 bilateral AUs and 32 side variants.
std::vector<std::string> ScanActorLabels();

// The scan actor's identity coefficients (on ICT's identity components 0-7).
const std::vector<double>& ScanIdentity();

// Builds the scan actor; `seed` varies the skin's mottling only.
ScanActor MakeScanActor(uint64_t seed);

}  // namespace facestudy::actors
