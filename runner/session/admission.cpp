#include "runner/session/admission.h"

#include "facestudy/common/option_field.h"

namespace facestudy::session {

AdmissionDecision Admit(const ParticipantRecord& r, const AdmissionWishes& w) {
  AdmissionDecision d;
  if (r.known && r.finished) {
    if (w.again) {
      d.admission = Admission::kRunAgain;
      return d;
    }
    d.admission = Admission::kRefusedFinished;
    d.message =
        "has already finished this study (pass " + OptionField("allow_finished") + " to run more)";
    d.participant_message = "this participant has already finished the study";
    return d;
  }
  if (r.known && r.has_answers) {
    if (w.resume) {
      d.admission = Admission::kResume;
      return d;
    }
    d.admission = Admission::kRefusedInterrupted;
    d.message = "has an interrupted session in " + r.study + ": pass " + OptionField("resume") +
                " to continue it";
    d.participant_message = "this participant's session was interrupted: ask the experimenter";
    return d;
  }
  d.admission = Admission::kStart;
  return d;
}

}  // namespace facestudy::session
