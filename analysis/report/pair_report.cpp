#include "analysis/report/pair_report.h"

#include "analysis/report/json_number.h"

namespace facestudy::report {

namespace {
using nlohmann::json;

const char* TailName(stats::Tail tail) {
  switch (tail) {
    case stats::Tail::kGreater:
      return "greater";
    case stats::Tail::kLess:
      return "less";
    case stats::Tail::kTwo:
      break;
  }
  return "two-sided";
}

json CellJson(const study::PairCell& c) {
  const stats::OneSampleT& t = c.test;
  return json({{"item", c.item},
               {"trials", c.trials},
               {"wins", c.wins},
               {"proportion", JsonNumber(c.proportion)},
               {"proportion_ci", {JsonNumber(c.interval.low), JsonNumber(c.interval.high)}},
               {"n", t.n},
               {"mean", JsonNumber(t.mean)},
               {"sd", JsonNumber(t.sd)},
               {"t", JsonNumber(t.t)},
               {"df", JsonNumber(t.df)},
               {"p", JsonNumber(t.p)},
               {"p_holm", JsonNumber(c.p_holm)},
               {"cohen_d", JsonNumber(t.cohen_d)},
               {"cohen_d_ci", {JsonNumber(t.d_ci_low), JsonNumber(t.d_ci_high)}},
               {"bf10", JsonNumber(c.bayes.bf10)},
               {"bf_plus0", JsonNumber(c.bayes.bf_plus0)},
               {"bf_minus0", JsonNumber(c.bayes.bf_minus0)}});
}
}  // namespace

json PairAnalysisJson(const study::PairAnalysis& a) {
  json pairs = json::array();
  for (const study::PairResult& r : a.pairs) {
    json items = json::array();
    for (const study::PairCell& c : r.items) items.push_back(CellJson(c));
    pairs.push_back({{"first", r.first},
                     {"second", r.second},
                     {"participants", r.participants.size()},
                     {"overall", CellJson(r.overall)},
                     {"items", items}});
  }
  return json({{"tail", TailName(a.tail)},
               {"confidence", a.confidence},
               {"items", a.items},
               {"notes", a.notes},
               {"pairs", pairs}});
}

}  // namespace facestudy::report
