#pragma once
// A participant's session::Session as the study's store holds it: the plan with its
// repeats, the answers so far, and whether they finished.

#include <string>

#include "runner/session/session.h"
#include "runner/store/study_store.h"

namespace facestudy::session {

inline Session StoredSession(const store::StudyStore& store, const std::string& participant,
                             SessionRules rules) {
  return Session(std::move(rules), store.Plan(participant), store.Answers(participant),
                 store.IsFinished(participant));
}

}  // namespace facestudy::session
