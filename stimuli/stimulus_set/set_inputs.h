#pragma once
// What the stimulus-set pipeline reads before it renders anything (internal to
// stimulus_set.cpp), so that every problem with the inputs is found first: the scan
// model, the marker basis, the takes, and from a ground truth the expressions' names and
// the built-in takes' gaze.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "stimuli/model/obj.h"
#include "stimuli/solve/marker_basis.h"
#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::stimulus_set {

struct Inputs {
  model::BlendshapeModel scan;
  solve::MarkerBasis basis;
  std::vector<std::filesystem::path> takes;      // sorted
  std::map<std::string, std::string> names;      // file stem -> expression name
  std::map<std::string, Eigen::Matrix4Xd> gaze;  // file stem -> 4 x F, rad (ground truth)
  std::vector<std::string> warnings;             // about the model, printed once all is read
};

// Throws InputError for a model or basis that cannot be read, no common AU, a takes
// folder that is none or holds no take, or a ground truth that cannot be read.
Inputs ReadInputs(const StimulusSetOptions& options);

}  // namespace facestudy::stimulus_set
