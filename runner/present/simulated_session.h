#pragma once
// Simulated participants in the real window: the observer model (runner/simulate/
// window_observer.h) pressing the presenter's keys, for `run --simulated`, `simulate
// --visual` and the demo's visual session. This file is the adapter between the two: the
// observer says which side and what answer, the presenter's autopilot (autopilot.h) which
// key. Not here: the data-only simulation (simulate::Simulate), which needs no window.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runner/present/presenter.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"
#include "runner/simulate/window_observer.h"
#include "runner/store/study_store.h"

namespace facestudy::present {

// The autopilot of `observer` on `protocol`'s keys: a trial, and each further question of
// it (WindowObserver::NextQuestion), gets key_left or key_right after the observer's
// delay; a question the key of the observer's answer
// (questionnaire_keys.h; "1" for an item it has no answer to or no key gives), a text screen
// SPACE, each after 0.05 s.
Autopilot ObserverAutopilot(const protocol::Protocol& protocol,
                            std::shared_ptr<simulate::WindowObserver> observer);

// SessionOptions for simulated participant `index` (from 1) of a simulation with `seed`
// and `model`, as `id`: the participant, resume (a simulated session continues where it
// stopped), and ObserverAutopilot of a WindowObserver (full_rt: the model's reaction
// times, about 1.7 s; else 0.15-0.4 s). The other fields keep their defaults.
SessionOptions SimulatedSessionOptions(const protocol::Protocol& protocol, const std::string& id,
                                       uint64_t seed, int index, bool full_rt = false,
                                       const simulate::ObserverModel& model = {});

struct WindowSimulationOptions {
  int participants = 19;  // S01 ... (simulate::SimulatedParticipantId)
  uint64_t seed = 1;
  bool full_rt = false;       // the model's reaction times, not 0.15-0.4 s
  bool realtime = false;      // SessionOptions::realtime
  std::string timing_policy;  // SessionOptions::timing_policy; "": the protocol's
  simulate::ObserverModel model;
};

struct WindowSimulationSummary {
  int trials = 0;  // recorded in the window, every participant
  // Each session's warnings, "ID: warning".
  std::vector<std::string> warnings;
  // "SIMULATED participants (not real data) in the real window: 24 trials", no newline.
  std::string BriefReport() const;
};

// Runs each of `options.participants` simulated participants whom session::Admit lets in
// (a finished one is skipped, an interrupted one resumes) through RunSession on `store`,
// in turn. Throws what RunSession throws.
WindowSimulationSummary SimulateInWindow(const protocol::Protocol& protocol,
                                         store::StudyStore& store,
                                         const WindowSimulationOptions& options);

}  // namespace facestudy::present
