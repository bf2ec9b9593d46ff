#pragma once
// Who may start, resume or run again a session: the one admission rule of the lab window
// (`run`, the demo, `simulate --visual`), the web study and the data-only simulator.
// Pure: it takes what the study's store says of the participant and what the caller
// wishes, and returns a typed decision with the words to refuse by. It reads nothing;
// StoredParticipant (stored_session.h) reads the store's part. Not here: whether the
// study may take the protocol (store::CheckStudyProtocol), the session's own steps
// (session.h).

#include <string>

namespace facestudy::session {

// What the study's store says of one participant.
struct ParticipantRecord {
  bool known = false;        // the store has the participant (a plan or a session)
  bool finished = false;     // their session ended with the questionnaire
  bool has_answers = false;  // at least one trial answered
  std::string study;         // the study folder, as messages name it
};

// What the caller asks for.
struct AdmissionWishes {
  // Continue an interrupted session (answers stored, not finished) at its first
  // unanswered trial. The web study and the simulators always resume; `run` only when
  // asked (--resume).
  bool resume = false;
  // Run a participant who already finished once more, as one who has not (new trials only;
  // the Options field `allow_finished`, --again).
  bool again = false;
};

enum class Admission {
  kStart,               // new, or known with no trial answered: the session starts
  kResume,              // interrupted, resume wished: it continues
  kRunAgain,            // finished, again wished: it runs again
  kRefusedFinished,     // finished, again not wished
  kRefusedInterrupted,  // interrupted, resume not wished
};

struct AdmissionDecision {
  Admission admission = Admission::kStart;
  // For the experimenter, after the participant's id (InputError(participant, 0, message)):
  // "has already finished this study (pass `allow_finished` to run more)" or "has an
  // interrupted session in STUDY: pass `resume` to continue it", Options fields as
  // OptionField names them; "" when admitted.
  std::string message;
  // For the participant at the page: "this participant has already finished the study";
  // "" when admitted (a page always resumes).
  std::string participant_message;
  bool admitted() const {
    return admission == Admission::kStart || admission == Admission::kResume ||
           admission == Admission::kRunAgain;
  }
};

// The decision for `record` under `wishes`: finished -> kRunAgain with `again`, else
// kRefusedFinished; answers stored and not finished -> kResume with `resume`, else
// kRefusedInterrupted; otherwise (unknown, or no trial answered) kStart.
AdmissionDecision Admit(const ParticipantRecord& record, const AdmissionWishes& wishes);

}  // namespace facestudy::session
