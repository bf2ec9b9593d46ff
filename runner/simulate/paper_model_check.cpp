#include "runner/simulate/paper_model_check.h"

#include "runner/protocol/protocol.h"
#include "runner/simulate/observer_file.h"

namespace facestudy::simulate {

report::ModelCheck PaperModelCheck(const PaperStudySimulator& sim, const ObserverModel& model,
                                   int studies, uint64_t our_seed, const std::string& model_text) {
  const std::vector<MomentRange> ranges = SimulatedRanges(sim, model, studies);
  const StudyMoments ours = sim.Study(model, our_seed);
  report::ModelCheck c;
  c.model = model_text + " " + std::to_string(studies) + " simulated studies of " +
            std::to_string(sim.participants()) + " participants and " +
            std::to_string(sim.expressions()) + " expressions (seeds 1 to " +
            std::to_string(studies) + "); this study is seed " + std::to_string(our_seed) + ".";
  c.compared = "Curio et al. 2006, 19 real observers";
  for (int k = 0; k < kPaperStatisticCount; ++k) {
    const PaperStatistic& st = PaperStatistics()[static_cast<size_t>(k)];
    const MomentRange& r = ranges[static_cast<size_t>(k)];
    c.rows.push_back({st.key, st.label, st.paper, ours[static_cast<size_t>(k)], r.low, r.median,
                      r.high, r.studies, r.inside, st.fitted});
  }
  return c;
}

PaperStudySimulator PaperSimulator(const PaperDesignOptions& o) {
  protocol::Protocol p = protocol::ReadProtocol(o.protocol);
  protocol::ResolvePairs(p, o.stimuli);
  return PaperStudySimulator(p, o.participants);
}

ObserverModel DesignObserverModel(const PaperDesignOptions& o) {
  return o.observer.empty() ? ObserverModel{} : ReadObserverModel(o.observer);
}

report::ModelCheck CheckObserverModel(const PaperDesignOptions& o) {
  const PaperStudySimulator sim = PaperSimulator(o);
  const std::string text = o.observer.empty() ? "The built-in observer model."
                                              : "The model of " + o.observer.string() + ".";
  return PaperModelCheck(sim, DesignObserverModel(o), o.studies, 1, text);
}

}  // namespace facestudy::simulate
