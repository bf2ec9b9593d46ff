#pragma once
// Gaze for the built-in takes: where the mocap actor looks while performing an
// expression, so that tracked eyes (retarget/eye_gaze.h) have something to follow and the
// ground truth can check how it is carried over.
//
// The actor fixates targets and jumps between them in saccades, and the gaze follows the
// head: the targets are fixed in the world, so while the head turns the eyes turn back
// to hold the target (the vestibulo-ocular reflex), as people's eyes do.
//   - The first fixation is on the camera (0, 0); each next target is drawn uniformly
//     within +-12 degrees of yaw and +-8 of pitch, each fixation held 0.25 to 0.8 s.
//   - A saccade of amplitude A (degrees) lasts D = 25 ms + 2.7 ms * A (the main sequence;
//     Carpenter 1988, Baloh et al. 1975) with a minimum-jerk profile, whose peak velocity
//     is 1.875 A / D: 360 deg/s for 10 degrees, 475 deg/s for 20.
//   - Eye in head = head^-1 * the target's direction, both eyes alike (targets far away:
//     no vergence).
// Frames and signs: the model frame, degrees, the order of retarget/eye_gaze.h: left eye
// yaw, left eye pitch, right eye yaw, right eye pitch; yaw > 0 toward +x (the actor's
// left), pitch > 0 up.

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "facestudy/common/random.h"

namespace facestudy::actors {

// The main sequence: the duration (s) of a saccade of `amplitude_deg`.
double SaccadeDurationS(double amplitude_deg);

// Eye-in-head gaze (degrees, F of 4) for a take of F frames at `rate_hz` whose head has
// rotated by `head_model[f]` (model frame, since frame 0), drawing from `rng`.
std::vector<std::array<double, 4>> ScriptedGaze(const std::vector<Eigen::Matrix3d>& head_model,
                                                double rate_hz, Random& rng);

}  // namespace facestudy::actors
