#pragma once
// The presenter: a 2AFC session in a real window (GLFW, OpenGL 3.3 core, swap interval 1).
// A start-up sync test measures the refresh (at least 50 intervals); without real vsync
// (Xvfb, virtual machines) the presenter says so, paces the swaps by the steady clock at
// the protocol's refresh rate, and records timing = "paced" (--strict refuses to run).
// Both clips of a pair are shown side by side in lockstep, frame k of both in the same
// swap, each movie frame held for refresh/fps refreshes, looping with an exact wrap until
// a left or right key. Every swap is timestamped; an interval over 1.5 periods counts as a
// dropped frame for the trial. Keys are timestamped in the event callback on the same
// clock; the reaction time runs from the onset of the trial's first frame. Instructions,
// block breaks and the questionnaire are text on screen (DejaVu Sans). Escape pauses;
// quitting keeps every recorded trial.
// Not implemented: decoding on background threads into ring buffers (a trial's two clips
// are decoded before it starts), GLX_OML_sync_control timestamps, visual-angle sizing.

#include <filesystem>
#include <functional>
#include <string>

#include "runner/protocol/protocol.h"
#include "runner/store/study_store.h"

namespace facestudy::present {

struct SessionOptions {
  std::string participant;
  bool strict = false;          // refuse to run without real vsync
  bool allow_finished = false;  // run a participant who already finished (new trials only)
  // Simulated participant: called at each screen with its kind ("instructions", "trial",
  // "question") and, for trials, whether A is on the left; returns the key name to press
  // and sets the delay in seconds before pressing it. Empty: real key presses.
  std::function<std::string(const std::string& kind, bool a_left, const std::string& item,
                            double* delay_s)>
      autopilot;
};

struct SessionSummary {
  int trials = 0, dropped_frames = 0;
  std::string timing_mode, driver;
  double measured_refresh_hz = 0;
  bool quit_early = false;
};

// Runs (or resumes) the participant's session. Throws InputError for no display, a
// finished participant (unless allowed), or --strict without vsync.
SessionSummary RunSession(const protocol::Protocol& protocol, store::StudyStore& store,
                          const SessionOptions& options);

}  // namespace facestudy::present
