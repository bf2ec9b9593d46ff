#pragma once
// The protocol's [catch] table: catch trials with a known right answer in every block
// (protocol.h CatchTrials), read into p.catch_trials. A part of the protocol reader
// (protocol.cpp), apart so that each file stays about one thing.

#include <toml++/toml.h>

#include <string>

#include "runner/protocol/protocol.h"

namespace facestudy::protocol {

// The most catch trials one block may hold.
inline constexpr int kMaxCatchPerBlock = 20;

// [catch]: optional; per_block (required, 1 to kMaxCatchPerBlock: catch trials in every
// block) and kind ("frozen" for a pairs design, "identical" for an XAB design; the
// default follows the design's kind, so it is read after ReadDesign). Leaves
// p.catch_trials empty (per_block 0) without the table. Throws InputError(file, line,
// problem) for an unknown key, a per_block out of range or not a whole number, an
// unknown kind, and a kind the design's trials cannot take (naming the one they take).
// Whether a block has trials enough for per_block is checked against the stimulus set
// (ResolvePairs).
void ReadCatch(const toml::table& root, const std::string& file, Protocol& p);

}  // namespace facestudy::protocol
