#pragma once
// A participant's trial list: from the study seed and the participant id alone, so it is
// the same on every run and every machine. Pairs are shuffled within each block; each
// pair shows A on the left in exactly half of the blocks, the blocks chosen at random.

#include <cstdint>
#include <string>
#include <vector>

#include "runner/protocol/protocol.h"

namespace facestudy::schedule {

struct PlannedTrial {
  int index = 0;  // 1-based presentation order
  int block = 0;  // 1-based
  std::string expression;
  bool a_left = false;
  int repeat_of = 0;  // index of the trial this repeats (a dropped-frame repeat), 0: none
};

std::vector<PlannedTrial> MakeSchedule(const protocol::Protocol& p, const std::string& participant);

// The seed of a participant's schedule (FNV-1a of the id mixed with the study seed).
uint64_t ParticipantSeed(long long study_seed, const std::string& participant);

}  // namespace facestudy::schedule
