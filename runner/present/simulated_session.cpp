#include "runner/present/simulated_session.h"

#include "runner/present/questionnaire_keys.h"
#include "runner/session/admission.h"
#include "runner/session/stored_session.h"

namespace facestudy::present {

namespace {
constexpr double kScreenDelayS = 0.05;  // before a text screen's or a question's key
}  // namespace

Autopilot ObserverAutopilot(const protocol::Protocol& p,
                            std::shared_ptr<simulate::WindowObserver> observer) {
  return
      [observer, keys = std::make_pair(p.key_left, p.key_right), questionnaire = p.questionnaire](
          ScreenKind kind, bool a_left, const std::string& item) -> AutopilotKey {
        switch (kind) {
          case ScreenKind::kTrial:
          case ScreenKind::kCatchTrial: {
            const simulate::SimulatedResponse r =
                observer->NextTrial(item, a_left, kind == ScreenKind::kCatchTrial);
            return {r.left ? keys.first : keys.second, r.rt_s};
          }
          case ScreenKind::kFurtherQuestion: {  // item: the question's id
            const simulate::SimulatedResponse r = observer->NextQuestion(item, a_left);
            return {r.left ? keys.first : keys.second, r.rt_s};
          }
          case ScreenKind::kQuestion:
            for (const protocol::QuestionnaireItem& q : questionnaire)
              if (q.id == item) {
                const std::string key = QuestionnaireKey(q, observer->Answer(q));
                return {key.empty() ? "1" : key, kScreenDelayS};
              }
            return {"1", kScreenDelayS};
          case ScreenKind::kInstructions:
            break;
        }
        return {"SPACE", kScreenDelayS};
      };
}

SessionOptions SimulatedSessionOptions(const protocol::Protocol& p, const std::string& id,
                                       uint64_t seed, int index, bool full_rt,
                                       const simulate::ObserverModel& model) {
  SessionOptions o;
  o.participant = id;
  o.resume = true;
  o.autopilot = ObserverAutopilot(
      p, std::make_shared<simulate::WindowObserver>(p, seed, index, full_rt, model));
  return o;
}

std::string WindowSimulationSummary::BriefReport() const {
  return "SIMULATED participants (not real data) in the real window: " + std::to_string(trials) +
         " trials";
}

WindowSimulationSummary SimulateInWindow(const protocol::Protocol& p, store::StudyStore& store,
                                         const WindowSimulationOptions& w) {
  WindowSimulationSummary sum;
  for (int i = 1; i <= w.participants; ++i) {
    const std::string id = simulate::SimulatedParticipantId(i, w.participants);
    // As SimulatedSessionOptions asks: resumed, never run again.
    if (!session::Admit(session::StoredParticipant(store, id), {/*resume=*/true, /*again=*/false})
             .admitted())
      continue;
    SessionOptions o = SimulatedSessionOptions(p, id, w.seed, i, w.full_rt, w.model);
    o.realtime = w.realtime;
    o.timing_policy = w.timing_policy.empty() ? p.timing_policy : w.timing_policy;
    const SessionSummary r = RunSession(p, store, o);
    for (const std::string& warning : r.warnings) sum.warnings.push_back(id + ": " + warning);
    sum.trials += r.trials;
  }
  return sum;
}

}  // namespace facestudy::present
