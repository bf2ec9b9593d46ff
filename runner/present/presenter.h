#pragma once
// The presenter: a 2AFC session in a real window (GLFW, OpenGL 3.3 core, swap interval 1).
// A start-up sync test measures the refresh (at least 50 intervals); without real vsync
// (Xvfb, virtual machines) the presenter says so, paces the swaps by the steady clock at
// the protocol's refresh rate, and records timing = "paced" (a "vsync" timing policy
// refuses to run). The parts: GlfwDisplay (window, textures, swaps, key translation),
// pair_layout (the pair's size, pure maths), TextRenderer and TextScreens (instructions,
// pauses, questionnaire), PlayTrial (the trial loop, against the Display interface),
// host (machine name, real-time priority); this file ties them into a session.
// Both clips of a pair are shown side by side in lockstep, frame k of both in the same
// swap, each movie frame held for refresh/fps refreshes, looping with an exact wrap until
// a left or right key. Where the back buffer keeps its content over a swap (measured at
// start-up: Mesa's software drivers do, flipping GPU drivers do not), a refresh that holds
// the movie frame of the one before is a swap alone, and the next frame is uploaded on the
// refresh after a frame first shows; elsewhere every refresh is drawn whole (sessions
// record which: back_buffer). A design of several questions asks each in turn, its prompt
// in the band above the clips, the clips playing on (further_questions.h). Each clip is
// decoded on its own thread into a ring buffer ahead of display (runner/playback); the next
// trial's clips start decoding at the trial's last answer. The
// pair is sized in degrees of visual angle when the protocol gives pair_width_deg and
// viewing_distance_cm (the monitor's width from GLFW or monitor_width_mm), else fitted.
// Every swap is timestamped: GLX_OML_sync_control's UST/MSC where the driver offers it
// (MSC jumps count dropped refreshes), else glFinish plus the steady clock (an interval
// over 1.5 periods counts). A trial with drops is flagged and, when the protocol says
// repeat_dropped_trials, shown again at the end of its block (at most twice). Keys are
// timestamped in the event callback on the same clock; in paced mode events are handled
// while waiting for the next swap, so a key's time is exact to the event loop's wake-up;
// with vsync they are handled after each swap, up to one refresh late. The reaction time
// runs from the onset of the trial's first frame (a further question's from its prompt's).
// A rating design (acr) shows each trial's one clip centred, played once to its end, then
// the rating screen (rating_window.h), answered by mouse clicks or digit keys.
// Instructions, block breaks and the questionnaire are text on screen (DejaVu Sans). Escape pauses;
// quitting keeps every recorded trial. FACESTUDY_NO_OML=1 in the environment ignores the OML
// extension.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "runner/present/autopilot.h"
#include "runner/protocol/protocol.h"
#include "runner/store/study_store.h"

namespace facestudy::present {

struct SessionOptions {
  std::string participant;
  // The timing policy in force: "vsync" refuses to run without real vsync (the protocol's
  // [timing] policy, or --strict), "paced-ok" paces swaps by the clock and records it.
  std::string timing_policy = "paced-ok";
  bool allow_finished = false;  // run a participant who already finished (new trials only)
  // Continue an interrupted session (trials answered, not finished) at its first
  // unanswered trial; false refuses one (session::Admit).
  bool resume = false;
  // Real-time scheduling (SCHED_FIFO) for the presenter and the driver threads it starts,
  // as Psychtoolbox's Priority(): needs root or CAP_SYS_NICE / an rtprio limit, else the
  // session runs at normal priority with a warning. The decoder threads stay normal.
  bool realtime = false;
  int monitor = 0;  // GLFW's monitor index for full screen and visual angle; 0: primary
  // A simulated participant pressing the keys (autopilot.h; simulated_session.h makes one
  // of the observer model). Empty: real key presses.
  Autopilot autopilot;
};

struct SessionSummary {
  std::string participant;
  int trials = 0, dropped_refreshes = 0, repeated_trials = 0;
  std::string timing_mode, driver, timestamp_source;
  std::string scheduling = "normal";    // or "SCHED_FIFO 10"
  std::string back_buffer = "redrawn";  // or "kept" (see store::SessionInfo)
  double measured_refresh_hz = 0;
  double pair_width_deg = 0;  // as shown; 0 when fitted to the window
  double max_work_ms = 0;     // longest upload + draw (+ swap call when paced) of a refresh
  std::vector<double> work_ms_medians;  // per trial
  bool quit_early = false;
  // The sound output device ([audio]); "" when the trials play silent.
  std::string sound_device;
  // The trials' sound offsets (first sample at the output minus the first frame's flip),
  // ms; empty without sound.
  std::vector<double> audio_offsets_ms;
  // What the caller should tell the experimenter: no vsync, no real-time priority, a pair
  // shown smaller than asked, trials repeated for dropped refreshes.
  std::vector<std::string> warnings;

  // One line for the experimenter: "P01: 24 trials recorded, 0 dropped refreshes, 0 trials
  // repeated, timing vsync (measured 60.0 Hz, SOURCE, normal, back buffer redrawn), work per
  // refresh: median 1.23 ms, max 4.56 ms, DRIVER" (", quit early (recorded trials kept)"
  // when quit), no newline; with sound ", sound on DEVICE: offset to the first frame median
  // 0.01 ms, largest 0.03 ms" before it. The median is of work_ms_medians (the upper one of
  // an even count; 0 for none), milliseconds.
  std::string BriefReport() const;
};

// Runs (or resumes) the participant's session.
// Inputs: a protocol with its pairs resolved (every movie the same size); the study's
// store; the options.
// Outputs: the session's trials, answers and timing in `store` (one committed
// transaction per trial), and the summary. Throws InputError for no display, a
// participant session::Admit refuses (finished without allow_finished, interrupted
// without resume), or a "vsync" timing policy without vsync; a refused session stores
// nothing.
SessionSummary RunSession(const protocol::Protocol& protocol, store::StudyStore& store,
                          const SessionOptions& options);

// The same with the store opened late: `open_store` is called once, after the movies,
// the display and its timing have passed, and returns the study's store (opened for
// writing, the study recorded). A session refused before then (no display, a monitor
// that does not exist, a "vsync" policy without vsync) has not touched the study at all,
// not even to give a new, empty study.sqlite its schema.
SessionSummary RunSession(const protocol::Protocol& protocol,
                          const std::function<store::StudyStore&()>& open_store,
                          const SessionOptions& options);

}  // namespace facestudy::present
