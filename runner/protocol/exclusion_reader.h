#pragma once
// The protocol's [exclusion] table: the exclusion rules a study declares before it runs,
// read into p.analysis.exclusions. A part of the protocol reader (protocol.cpp), apart so
// that each file stays about one thing. The rules, their units and ranges:
// analysis/study/exclusions.h.

#include <toml++/toml.h>

#include <string>

#include "runner/protocol/protocol.h"

namespace facestudy::protocol {

// [exclusion]: optional; each key a rule name (median_rt_below, one_side_above, ...), each
// value its bound, a number in the rule's unit (fractions 0-1, seconds, a count). Appends
// one study::ExclusionRule per key to p.analysis.exclusions, in the file's order, with the
// key's line. Throws InputError(file, line, problem) for a rule of an unknown name (the
// message lists the known ones), a bound out of the rule's range (CheckExclusionRule's
// words), a value that is not a number, [exclusion] that is not a table, and
// catch_correct_below in a protocol without catch trials (p.catch_trials, which ReadCatch
// has read before).
void ReadExclusion(const toml::table& root, const std::string& file, Protocol& p);

}  // namespace facestudy::protocol
