#pragma once
// The protocol's [online] table: how `facestudy serve` runs the study in participants'
// browsers (protocol.h OnlineOptions), read into p.online. A part of the protocol reader
// (protocol.cpp), apart so that each file stays about one thing.

#include <toml++/toml.h>

#include <string>

#include "runner/protocol/protocol.h"

namespace facestudy::protocol {

inline constexpr int kMaxCells = 64;  // counterbalancing cells a protocol may declare

// [online]: optional, every key too. Throws InputError(file, line, problem) for an
// unknown key, a wrong type, a completion URL that is not http(s) or holds a space, quote
// or angle bracket, a completion, screen-out or Prolific study id that is not letters and
// digits, virtual_chinrest without card_calibration, cells out of 0..kMaxCells, a quota
// without cells or below 1, abandon_after_minutes not above 0, devices other than "any",
// "desktop" or "mobile", a negative minimum window, and max_repeat_fraction outside 0..1.
void ReadOnline(const toml::table& root, const std::string& file, Protocol& p);

}  // namespace facestudy::protocol
