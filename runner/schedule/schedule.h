#pragma once
// A participant's trial list: from the study seed and the participant id alone, so it is
// the same on every run and every machine. Every block shows every pair (item x
// condition pair) once, in a shuffled order, and each pair shows its first condition on
// the left in exactly half of the blocks.
//
// Two rules assign the sides, and a protocol's plans never change between versions:
// - schedule 1, the paper's A-against-B protocols (no [design] table): per pair, a random
//   half of the blocks;
// - schedule 2, every protocol with a [design] table or more than one condition pair:
//   also balanced within each block, where each condition pair shows its first condition
//   on the left for half of the items (for an odd item count, one more or one fewer).
//
// A rating design (kind "acr" or "dcr") shows every item x rated condition once a block in
// a shuffled order, each with a_left true (a rated clip has no side); a MUSHRA design
// every item once a block, its hidden clips in the order HiddenOrder draws.
//
// With [catch] (protocol::CatchTrials), every block also holds per_block catch trials
// (PlannedTrial::catch_kind set, their pairs Protocol::catch_pairs), drawn from a stream
// of their own, so the other trials keep the order and the sides they have without them:
// each catch trial comes right after a trial of the design (never first in a block, and
// never two in a row while per_block is at most the block's trials, which ResolvePairs
// requires); their items cycle through the set's items in a shuffled order, each once
// before any again; their right clip (condition_a) is on the left in exactly half of a
// participant's catch trials (the block count is even).

#include <cstdint>
#include <string>
#include <vector>

#include "runner/protocol/protocol.h"

namespace facestudy::schedule {

struct PlannedTrial {
  int index = 0;  // 1-based presentation order
  int block = 0;  // 1-based
  std::string expression;
  bool a_left = false;  // condition_a is on the left
  int repeat_of = 0;    // index of the trial this repeats (a dropped-frame repeat), 0: none
  std::string condition_a = "A", condition_b = "B";  // the pair's, in the design's order
  // A catch trial's kind ("frozen" or "identical", protocol::CatchTrials); its pair is one
  // of Protocol::catch_pairs and its right answer condition_a. Empty: not a catch trial.
  std::string catch_kind = {};
};

// 1 or 2, by the rules above.
int ScheduleRule(const protocol::Protocol& p);

// The participant's trials in presentation order, index 1..n over all of them (catch
// trials included), blocks 1..p.blocks. Needs p's pairs (and catch pairs) resolved.
std::vector<PlannedTrial> MakeSchedule(const protocol::Protocol& p, const std::string& participant);

// The schedule of counterbalancing cell `cell` (1..p.online.cells) of an online study,
// every participant of the cell's: an odd cell's is MakeSchedule(p, "cell<cell>"), an
// even cell's the odd one's before it with every trial's sides mirrored (a_left flipped),
// so that each pair of cells shows every trial on both sides (in a rating design, whose
// clips have no side, the even cell sees each block's trials in reverse order).
std::vector<PlannedTrial> CellSchedule(const protocol::Protocol& p, int cell);

// The order in which a MUSHRA trial shows its `clips` hidden clips (protocol::Pair::hidden):
// out[i] is the hidden clip shown i-th (0-based), a permutation of 0 .. clips-1 drawn for
// participant `participant`'s trial `trial` (1 ..) from the study's seed, so that the
// server and the page agree on it without storing it; the store keeps each rating's
// position. Throws std::invalid_argument for clips < 1.
std::vector<int> HiddenOrder(long long study_seed, const std::string& participant, int trial,
                             int clips);

// The seed of a participant's schedule (FNV-1a of the id mixed with the study seed).
uint64_t ParticipantSeed(long long study_seed, const std::string& participant);

}  // namespace facestudy::schedule
