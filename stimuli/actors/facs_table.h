#pragma once
// FACS Action Units as combinations of ICT-FaceKit / ARKit expression shapes. One table,
// used by the scan actor (its AU shapes), the mocap actor (its marker motion), the README
// and `--model` (glTF faces whose morph targets carry ARKit names).
//
// An entry is a weighted sum of shapes: AU01 = browInnerUp_L + browInnerUp_R. Side
// variants (AU01L, AU01R: the actor's left / right) keep the terms of that side and
// exist where every term comes in _L / _R pairs. Where ICT has no single shape for an
// action (AU23, AU25, AU26) the entry is a documented combination.

#include <string>
#include <vector>

namespace facestudy::actors {

struct ShapeTerm {
  std::string shape;  // ICT name, "mouthSmile_L"
  double weight = 1.0;
};

struct FacsEntry {
  std::string label;  // canonical AU label, "AU12", "AU12L"
  std::string name;   // FACS name, "Lip Corner Puller"
  std::vector<ShapeTerm> terms;
  std::string note;  // why a combination, when it is one
};

// The scan model's actions: 25 bilateral AUs (1, 2, 4, 5, 6, 7, 9, 10, 12, 13, 14, 15,
// 16, 17, 18, 20, 22, 23, 24, 25, 26, 27, 28, 29, 45) and the L/R variants of the 16 of
// them made of sided shapes; sorted by label.
const std::vector<FacsEntry>& FacsTable();

// Actions the mocap actor performs that the scan model does not have (AU11, AU38, AU41),
// also as combinations of ICT shapes.
const std::vector<FacsEntry>& MocapOnlyActions();

// The entry of `label` in either table; nullptr when there is none.
const FacsEntry* FindFacsEntry(const std::string& label);

// ARKit's own blendshape names ("mouthSmileLeft", "jawOpen") to ICT's ("mouthSmile_L");
// an ICT name is returned unchanged; "" when `name` is neither.
std::string IctShapeName(const std::string& name);

}  // namespace facestudy::actors
