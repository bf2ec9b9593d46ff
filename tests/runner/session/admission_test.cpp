// The admission rule: every combination of what the store holds and what is wished, with
// the words a refusal gives (the CLI turns `allow_finished` into --again and `resume`
// into --resume; tests/cli greps "already finished" and "interrupted session").
#include "runner/session/admission.h"

#include <gtest/gtest.h>

namespace facestudy::session {
namespace {

ParticipantRecord Record(bool known, bool finished, bool has_answers) {
  return {known, finished, has_answers, "studies/pilot"};
}

TEST(Admission, ANewParticipantStartsWhateverIsWished) {
  for (bool resume : {false, true})
    for (bool again : {false, true}) {
      const AdmissionDecision d = Admit(Record(false, false, false), {resume, again});
      EXPECT_EQ(d.admission, Admission::kStart);
      EXPECT_TRUE(d.admitted());
      EXPECT_EQ(d.message, "");
      EXPECT_EQ(d.participant_message, "");
    }
}

TEST(Admission, AKnownParticipantWithNoAnswerStartsWithoutResume) {
  EXPECT_EQ(Admit(Record(true, false, false), {false, false}).admission, Admission::kStart);
}

TEST(Admission, AFinishedParticipantIsRefusedUnlessAgainIsWished) {
  const AdmissionDecision refused = Admit(Record(true, true, true), {true, false});
  EXPECT_EQ(refused.admission, Admission::kRefusedFinished);
  EXPECT_FALSE(refused.admitted());
  EXPECT_EQ(refused.message, "has already finished this study (pass `allow_finished` to run more)");
  EXPECT_EQ(refused.participant_message, "this participant has already finished the study");

  const AdmissionDecision again = Admit(Record(true, true, true), {false, true});
  EXPECT_EQ(again.admission, Admission::kRunAgain);
  EXPECT_TRUE(again.admitted());
  EXPECT_EQ(again.message, "");
}

TEST(Admission, AnInterruptedSessionNeedsResume) {
  const AdmissionDecision refused = Admit(Record(true, false, true), {false, true});
  EXPECT_EQ(refused.admission, Admission::kRefusedInterrupted);
  EXPECT_FALSE(refused.admitted());
  EXPECT_EQ(refused.message,
            "has an interrupted session in studies/pilot: pass `resume` to continue it");
  EXPECT_NE(refused.participant_message, "");

  const AdmissionDecision resumed = Admit(Record(true, false, true), {true, false});
  EXPECT_EQ(resumed.admission, Admission::kResume);
  EXPECT_TRUE(resumed.admitted());
}

TEST(Admission, FinishedGoesBeforeInterrupted) {
  // A finished participant has answers too: the refusal names --again, not --resume.
  EXPECT_EQ(Admit(Record(true, true, true), {false, false}).admission, Admission::kRefusedFinished);
}

TEST(Admission, AnUnknownParticipantIsNeverFinished) {
  // What the store says of one it does not hold: nothing, whatever the other fields.
  EXPECT_EQ(Admit(Record(false, true, true), {false, false}).admission, Admission::kStart);
}

}  // namespace
}  // namespace facestudy::session
