#pragma once
// One trial on a Display: its clips (a pair, or an XAB trial's two candidates and the
// reference) in lockstep until a response key, with the frame
// holds, the drop count and the work per refresh measured. Talks to the display only
// through the Display interface, so it is tested against a fake one with no window.
//
// Movie frame k of every clip shows from refresh k * R on (R = refreshes per movie
// frame), in the same swap. With R > 1, frame k + 1 goes into the other texture set on
// the refresh after frame k first shows, so no refresh both uploads and draws; with a
// kept back buffer the held refreshes draw nothing (a swap alone).

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "runner/input/keys.h"
#include "runner/present/display.h"
#include "runner/present/pacer.h"

namespace facestudy::present {

// The next movie frame of one clip, in the display's layout (BGRA, rows bottom-up).
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual const std::vector<uint8_t>& Pop() = 0;
};

struct TrialPlayback {
  int refreshes_per_movie_frame = 1;       // R >= 1
  bool kept_back_buffer = false;           // held refreshes swap without drawing
  std::vector<std::string> response_keys;  // key names that answer (left, right)
  std::string auto_key;                    // simulated participant: key to press,
  double auto_delay_s = 0;                 //   this long after the first frame
  bool photodiode = false;                 // draw the patch: white on even movie frames
  // The trial's sound: called once, with the predicted flip of the first frame, at least
  // sound_lead_s before it: the trial first shows the clips' background alone for
  // SoundLeadRefreshes(sound_lead_s, period) refreshes (trial_sound.h), and predicts
  // frame 0's flip after the first of them, a whole number of periods on. Null: no sound,
  // no lead.
  std::function<void(Clock::time_point)> start_sound = {};
  double sound_lead_s = 0;  // s
  // > 0: the clip plays once, its movie frames 0 .. once_frames - 1, and the trial ends
  // after the last one's refreshes with the key "END" (a rating trial's clip played to its
  // end); response keys still end it earlier. 0: the clips loop until a response.
  int once_frames = 0;
};

struct TrialRun {
  input::KeyEvent key;  // a response key, ESCAPE (pressed, or the window closed) or END
  SwapTime onset;       // the swap that showed the first frame
  int refreshes = 0;    // swaps from the first frame to the response
  int dropped = 0;      // refreshes missed: MSC jumps, or intervals over 1.5 periods
  double interval_max_s = 0;
  std::vector<double> work_ms;       // per refresh: upload + draw (+ the swap call, paced)
  std::vector<double> new_frame_ms;  // the same, on refreshes that show a new movie frame
  // With a sound (TrialPlayback::start_sound): the refreshes of background before the
  // first frame, and the first frame's flip as predicted when the sound was scheduled.
  int lead_refreshes = 0;
  Clock::time_point predicted_onset{};
  // The sound's first sample at the output minus the first frame's flip (onset), ms, as
  // the caller measured it; NaN: the trial played no sound.
  double audio_offset_ms = std::nan("");
};

// Plays until a response. `clips` are the trial's clips by side (Display::UploadClip's:
// left, right and, in an XAB trial, the reference), two or three, each giving the same
// movie frame index on every Pop. Keys pressed before the first frame's onset are
// ignored, so a response's time is never before onset.
TrialRun PlayTrial(Display& display, Pacer& pacer, const std::vector<FrameSource*>& clips,
                   const TrialPlayback& playback);
// A pair: PlayTrial(display, pacer, {&left, &right}, playback).
TrialRun PlayTrial(Display& display, Pacer& pacer, FrameSource& left, FrameSource& right,
                   const TrialPlayback& playback);

}  // namespace facestudy::present
