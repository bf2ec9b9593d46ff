#pragma once
// The sessions of simulated participants, as `simulate` runs them for choices (observer.h)
// and ratings (rater.h): each participant ("S01", ...) admitted unless finished (an
// interrupted one continues), given its plan, a session begun, every trial the session
// asks for answered and recorded in the store, the questionnaire answered, the session
// finished. What the participant answers is the caller's.

#include <functional>
#include <map>
#include <string>

#include "runner/protocol/protocol.h"
#include "runner/schedule/schedule.h"
#include "runner/session/session.h"
#include "runner/store/study_store.h"

namespace facestudy::simulate {

// One simulated trial: what the session core is told and what the store records
// (its repeat_of is the driver's).
struct SimulatedTrial {
  session::TrialAnswer answer;
  store::TrialRecord record;
};

// Participant `index` (from 1) with id `id` answers planned trial `trial`.
using AnswerTrial = std::function<SimulatedTrial(int index, const std::string& id,
                                                 const schedule::PlannedTrial& trial)>;
// Participant `index`'s questionnaire answers, item id -> answer.
using AnswerQuestionnaire = std::function<std::map<std::string, std::string>(int index)>;

// Runs participants 1 .. n of `protocol` (pairs resolved) into `store`; returns how many
// were run (finished ones skipped). Throws std::logic_error where the session refuses an
// answer or trials remain at the end (a simulator's fault, not the input's).
int RunSimulatedSessions(const protocol::Protocol& protocol, store::StudyStore& store, int n,
                         const AnswerTrial& answer, const AnswerQuestionnaire& questionnaire);

}  // namespace facestudy::simulate
