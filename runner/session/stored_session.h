#pragma once
// A participant's session::Session as the study's store holds it: the plan with its
// repeats, the answers so far, and whether they finished; and what admission.h needs of it.

#include <filesystem>
#include <string>

#include "runner/session/admission.h"
#include "runner/session/session.h"
#include "runner/store/study_store.h"

namespace facestudy::session {

inline Session StoredSession(const store::StudyStore& store, const std::string& participant,
                             SessionRules rules) {
  return Session(std::move(rules), store.Plan(participant), store.Answers(participant),
                 store.IsFinished(participant));
}

// What `store` holds of `participant` for Admit: known, finished, any trial answered; the
// study named as the folder of store.path().
inline ParticipantRecord StoredParticipant(const store::StudyStore& store,
                                           const std::string& participant) {
  ParticipantRecord r;
  r.known = store.HasParticipant(participant);
  r.finished = r.known && store.IsFinished(participant);
  r.has_answers = r.known && !store.Answers(participant).empty();
  r.study = std::filesystem::path(store.path()).parent_path().string();
  return r;
}

}  // namespace facestudy::session
