#pragma once
// FACS Action Units as displacement fields over the procedural face (face_shape.h).
// Each AU is a sum of Gaussian components placed where FACS says the action shows
// (Ekman, Friesen & Hager 2002), moving the skin in the direction it describes, by
// millimetres typical of an adult face at full (apex) intensity.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "stimuli/actors/face_shape.h"

namespace facestudy::actors {

struct AuComponent {
  double s, t;                      // centre, normalised face coordinates
  double rs, rt;                    // radii, normalised
  Eigen::Vector3d displacement_mm;  // at the centre, reference face (half height 96 mm)
  enum class Lip { kAny, kUpper, kLower } lip = Lip::kAny;
  bool mirror = true;  // also at -s, with x negated (a bilateral action)
};

struct ActionUnitSpec {
  std::string label;  // canonical, "AU12" (bilateral)
  std::string name;   // FACS name, "Lip Corner Puller"
  std::vector<AuComponent> components;
};

// Every bilateral AU the generator knows (AU1 ... AU45 and a few more).
const std::vector<ActionUnitSpec>& AuCatalogue();

// The spec of a bilateral AU label ("AU12"); nullptr when unknown.
const ActionUnitSpec* FindAu(const std::string& label);

// True if FACS codes this AU unilaterally too (L/R variants exist).
bool HasSides(const std::string& label);

// Displacement (mm, model frame) of AU `label` ("AU12", "AU12L", "AU12R") at full
// intensity for a point of the face at (s, t) with upper-lip weight `upper` (1 upper
// lip, 0 lower lip), on identity `id` (scaled by its half height). Unknown label: zero.
Eigen::Vector3d AuDisplacement(const std::string& label, double s, double t, double upper,
                               const Identity& id);

}  // namespace facestudy::actors
