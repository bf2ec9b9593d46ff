#pragma once
// Whether a protocol may run in participants' browsers as far as its timing goes: a
// browser cannot promise vsync-locked presentation, so a protocol whose [timing] policy
// is "vsync" runs online only when its [online] allow_browser_timing says so (its
// sessions are then marked browser). The movies' own checks are the web server's.

#include "runner/protocol/protocol.h"

namespace facestudy::web {

// Throws InputError(protocol.file) when protocol.timing_policy is "vsync" and
// protocol.online.allow_browser_timing is false; returns otherwise. Reads nothing, so it
// can run before the study folder or the stimuli are touched.
void CheckBrowserTiming(const protocol::Protocol& protocol);

}  // namespace facestudy::web
