#pragma once
// The eyes a stimulus set draws: --eyes resolved (auto: tracked for captures with gaze on a
// face with eyeballs, none otherwise), and for tracked eyes the scene's eye rig and lid
// rig. Internal to the stimulus-set pipeline.

#include <vector>

#include "stimuli/model/mesh.h"
#include "stimuli/stimulus_set/movie_jobs.h"
#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::stimulus_set {

// o.eyes resolved for `scan` and the takes `jobs` (their gaze); with tracked eyes,
// scene.eye_rig and scene.lids set from the scan model's eyeballs and look shapes.
// Throws InputError for --eyes tracked on a model without eyeballs; a warning in `sum`
// for tracked eyes and no take with gaze.
EyeGeometry UseEyes(const StimulusSetOptions& o, const model::BlendshapeModel& scan,
                    const std::vector<TakeJob>& jobs, MovieScene& scene, StimulusSetSummary& sum);

}  // namespace facestudy::stimulus_set
