#pragma once
// The device check a participant's page runs before anything else (instructions,
// calibration, consent): what the browser found out about itself, and the protocol's
// verdict on it, in words a participant understands. The page measures; the server
// decides (one rule for every page), and stores both.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "runner/protocol/protocol.h"

namespace facestudy::web {

// What the page measured (POST /api/device).
struct DeviceFindings {
  bool webcodecs = false;           // a VideoDecoder that takes the clips' H.264 profile
  bool audio = false;               // an AudioContext that runs (asked only when trials play sound)
  int width_px = 0, height_px = 0;  // the page's window, CSS px
  double refresh_hz = 0;            // measured from requestAnimationFrame
  // The heaviest clip of the study decoded once as fast as the browser can, s, against
  // its duration, s; decode_s < 0 when it could not be decoded at all.
  double decode_s = -1, clip_s = 0;
  bool mobile = false, touch = false;  // a phone or tablet; a touch screen
};

struct DeviceVerdict {
  bool passed = true;
  std::vector<std::string> failed;   // the checks failed: "webcodecs", "audio", "window", ...
  std::vector<std::string> reasons;  // one sentence each, for the participant
};

// The share of real time a trial's clips take to decode at most, decoded together: a
// machine that needs more is turned away (it would drop frames), 20 % kept in hand.
inline constexpr double kMaxDecodeShare = 0.8;

// The findings of a body {webcodecs, audio, width, height, refresh_hz, decode_s, clip_s,
// mobile, touch}: WebError 400 naming the field for one missing, of the wrong type or out
// of range (width and height 1 to 100000, refresh 1 to 1000 Hz, decode_s -1 to 3600,
// clip_s 0 to 3600).
DeviceFindings ParseDeviceFindings(const nlohmann::json& body);

// The verdict of protocol `p` on `f`, for trials that show `clips_per_trial` clips at once
// (2 for pairs, 3 for XAB): WebCodecs; sound when p's trials play it; the window against
// [online] min_width_px x min_height_px; a refresh rate of at least the movies' rate (5 %
// tolerance); decoding fast enough (clips_per_trial x decode_s <= kMaxDecodeShare x
// clip_s); [online] devices ("desktop": no phone or tablet; "mobile": only those).
DeviceVerdict JudgeDevice(const protocol::Protocol& p, const DeviceFindings& f,
                          int clips_per_trial);

// The findings and the verdict as stored (online_participants.device_check) and sent
// back: {webcodecs, ..., passed, failed[], reasons[]}.
std::string DeviceCheckJson(const DeviceFindings& f, const DeviceVerdict& v);

}  // namespace facestudy::web
