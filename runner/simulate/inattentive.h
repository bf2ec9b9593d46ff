#pragma once
// Simulated participants who do not attend (`facestudy simulate --inattentive FRACTION`):
// which of a simulation's participants they are, and how they answer: at random (each
// side with probability 0.5, whatever the pair, without a preference or a side bias) and
// fast. They are there so that a study's exclusion rules (analysis/study/exclusions.h)
// can be tested against participants known to be inattentive.

#include <cstdint>
#include <string>
#include <vector>

#include "runner/simulate/observer.h"

namespace facestudy::simulate {

// Their reaction times: lognormal with this median (s) and SD of log(rt), at least the floor.
inline constexpr double kInattentiveRtMedianS = 0.35;
inline constexpr double kInattentiveRtLogSd = 0.3;
inline constexpr double kInattentiveRtFloorS = 0.15;

// The inattentive participants of a simulation of `count` participants with `seed`: their
// indices (from 1, as SimulatedParticipantId takes them), ascending; round(fraction x
// count) of them (half away from zero), drawn without replacement from a stream of the
// seed alone, so the same seed and count give the same ones. `fraction` in [0, 1] and
// `count` >= 0, else std::invalid_argument (the command line checks both).
std::vector<int> InattentiveParticipants(int count, double fraction, uint64_t seed);

// The ids of `indices` (SimulatedParticipantId of each, of `count`) as a JSON array, as
// the store keeps them (study value "simulated_inattentive"): ["S03","S17"].
std::string InattentiveIdsJson(const std::vector<int>& indices, int count);

// Trial `trial` (from 1) of inattentive participant `index` of a simulation with `seed`:
// left with probability 0.5; rt_s as above. Each trial draws from its own stream (as
// DrawResponse does), so a resumed session gives the same data.
SimulatedResponse DrawInattentiveResponse(uint64_t seed, int index, int trial);

}  // namespace facestudy::simulate
