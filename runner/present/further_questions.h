#pragma once
// A trial's further questions in the lab window: after the key that answers the design's
// first question, each later question in turn, its prompt in the question band above the
// clips, the trial's clips playing on (they loop) until a left/right key or Escape. Talks to
// the window only through Display and a function that sets the band's text, so it runs
// against a fake display in the tests. Not here: the first question (presenter.cpp), what
// an answer must hold (session::Session::Answer), where it is stored (store::StudyStore).

#include <functional>
#include <string>
#include <vector>

#include "runner/present/autopilot.h"
#include "runner/present/trial_loop.h"
#include "runner/protocol/protocol.h"
#include "runner/store/study_store.h"

namespace facestudy::present {

// Shows `prompt` in the question band from the next full redraw of the trial on (the lab
// window: GlfwDisplay::SetTrialText); "" shows none.
using ShowPrompt = std::function<void(const std::string& prompt)>;

struct FurtherAnswers {
  // One per question asked after the first, in the design's order: its key and timing.
  // With `escaped`, the last one is Escape's and the questions after it were not asked.
  std::vector<TrialRun> runs;
  bool escaped = false;  // Escape (or the window closed): the trial is not answered
  // Per question after the first: true for the left clip (session::TrialAnswer's
  // further_left); empty when escaped.
  std::vector<bool> left;
};

// Asks questions[1..] in turn after the first question's key: shows each one's prompt with
// `show`, plays `clips` on (PlayTrial, `playback`'s keys and rates; onset and reaction time
// counted from that question's first refresh) until a response key or Escape, and stops at
// Escape. The simulated participant, when `autopilot` is set, gets
// ScreenKind::kFurtherQuestion with `a_left` and the question's id. Shows questions[0]'s
// prompt again before returning, whatever happened. `playback.response_keys` are the left
// and right keys, in that order. A design of one question asks nothing.
FurtherAnswers AskFurtherQuestions(Display& display, Pacer& pacer,
                                   const std::vector<FrameSource*>& clips, TrialPlayback playback,
                                   const std::vector<protocol::Question>& questions,
                                   const ShowPrompt& show, const Autopilot& autopilot, bool a_left);

// The answers as the store keeps them (TrialRecord::further): for answers.runs[k], the id of
// questions[k + 1], the side (left), chose_a (1 when the side is the one `a_left` puts the
// pair's first condition on) and rt_s (s from that question's onset to its key, >= 0).
// Empty when escaped.
std::vector<store::QuestionResponse> FurtherResponses(
    const std::vector<protocol::Question>& questions, const FurtherAnswers& answers, bool a_left);

// The timing of the whole trial: `first`'s key, onset and refreshes (to the first answer),
// the dropped refreshes of all runs summed, the work per refresh of all of them, and the
// longest interval of any.
TrialRun WholeTrial(const TrialRun& first, const std::vector<TrialRun>& further);

}  // namespace facestudy::present
