#include "runner/simulate/simulated_sessions.h"

#include <stdexcept>

#include "facestudy/common/version.h"
#include "runner/session/stored_session.h"
#include "runner/simulate/observer.h"

namespace facestudy::simulate {

int RunSimulatedSessions(const protocol::Protocol& p, store::StudyStore& store, int n,
                         const AnswerTrial& answer, const AnswerQuestionnaire& questionnaire) {
  int run = 0;
  for (int i = 1; i <= n; ++i) {
    const std::string id = SimulatedParticipantId(i, n);
    if (!session::Admit(session::StoredParticipant(store, id), {/*resume=*/true, /*again=*/false})
             .admitted())
      continue;
    store.SavePlan(id, schedule::MakeSchedule(p, id));
    const long long session =
        store.StartSession(id, {"simulated", "none (data-only)", "simulated", kVersion, 0});
    session::Session core = session::StoredSession(store, id, session::SessionRules::Of(p));
    for (session::Step step = core.StepAfterAnswers();
         step.kind == session::StepKind::kTrial || step.kind == session::StepKind::kBlockBreak;
         step = core.current()) {
      SimulatedTrial t = answer(i, id, core.trial(step.trial));
      const session::AnswerOutcome out = core.Answer(t.answer);
      if (out.verdict != session::Verdict::kRecord)
        throw std::logic_error("simulate: the session refused a simulated answer: " + out.message);
      t.record.repeat_of = out.repeat_of;
      store.RecordTrial(session, t.record, out.repeat);
    }
    store.SaveAnswers(id, questionnaire(i));
    if (!core.Finish()) throw std::logic_error("simulate: trials remain unanswered at the end");
    store.Finish(id, session);
    ++run;
  }
  return run;
}

}  // namespace facestudy::simulate
