#pragma once
// The protocol's [audio] table (audio_plan.h AudioPlan), read into p.audio. A part of the
// protocol reader (protocol.cpp), apart so that each file stays about one thing.

#include <toml++/toml.h>

#include <string>

#include "runner/protocol/protocol.h"

namespace facestudy::protocol {

// [audio]: optional; play ("left", "right", "reference" or "none": whose sound a trial
// plays; default "reference" for an XAB design, else "left"; in an acr or dcr design
// "rated", the default, or "none": the rated clip's sound, the trial's left clip), device (a
// part of the output device's name, case ignored; default: the default output), volume_db
// (a number, kMinVolumeDb to kMaxVolumeDb; default 0), required (default true) and
// headphone_check (the page's check before the trials: "none", the default, or
// "woods2017"). Read after ReadDesign: "reference" needs an XAB design. Leaves p.audio
// silent (given false, play kNone) without the table. Throws InputError(file, line,
// problem) for an unknown key, a value of the wrong type, an unknown play, "reference" in
// a pairs design, a MUSHRA design's table, a volume_db out of range or not finite, and a
// headphone_check that is neither. Whether the device exists is the session's check, on
// the machine that plays (sound/sound_devices.h SoundDeviceProblem).
void ReadAudio(const toml::table& root, const std::string& file, Protocol& p);

}  // namespace facestudy::protocol
