#pragma once
// The built-in head: the ICT-FaceKit face asset embedded in the program
// (stimuli/assets/ict_face), one person of it (identity coefficients), and its FACS
// Action Unit shapes (facs_table.h). Both built-in actors are people of this head.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "stimuli/actors/facs_table.h"
#include "stimuli/model/face_asset.h"

namespace facestudy::actors {

// The embedded asset, parsed once (thread-safe).
const model::FaceAsset& BuiltinFaceAsset();

struct Person {
  // 3 x V neutral positions, mm, model frame: x to the viewer's right (the actor's left),
  // y up, z towards the viewer; origin on the mid-line, halfway between the eye centres
  // and the mouth corners in height, at the depth of the inner eye corners.
  Eigen::Matrix3Xd neutral;
  // 3 x V unit normals of `neutral`.
  Eigen::Matrix3Xd normals;
};

// neutral + sum_k coefficients[k] x identity component k (as many as are given, at most
// the asset's), moved into the model frame.
Person MakePerson(const model::FaceAsset& asset, const std::vector<double>& coefficients);

// 3 x V displacement (mm) of `entry` at intensity 1: the weighted sum of its shapes.
// Throws std::logic_error for a shape the asset lacks (a defect of the table).
Eigen::Matrix3Xd EntryDelta(const model::FaceAsset& asset, const FacsEntry& entry);

// Landmark `k` (0-67 of Multi-PIE) of the asset.
int Landmark(const model::FaceAsset& asset, int k);

}  // namespace facestudy::actors
