#include "analysis/report/ratings_json.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/version.h"

namespace facestudy::report {

namespace {

using nlohmann::json;

json Number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json MosJson(const std::vector<study::Mos>& all) {
  json out = json::array();
  for (const study::Mos& m : all)
    if (m.item.empty())  // per condition; per item x condition: mos_items.csv
      out.push_back({{"question", m.question},
                     {"condition", m.condition},
                     {"participants", m.participants},
                     {"mean", Number(m.mean)},
                     {"sd", Number(m.sd)},
                     {"ci_low", Number(m.ci_low)},
                     {"ci_high", Number(m.ci_high)}});
  return out;
}

json ModelJson(const study::RatingsModel& m) {
  json j{{"question", m.question}, {"fitted", m.fitted}};
  if (!m.fitted) {
    j["why_not"] = m.not_fitted;
    return j;
  }
  json terms = json::array();
  if (m.linear) {
    for (size_t k = 0; k < m.lmm.names.size(); ++k) {
      const auto i = static_cast<Eigen::Index>(k);
      terms.push_back({{"term", k == 0 ? "intercept (" + m.conditions.front() + ")"
                                       : m.lmm.names[k] + " vs " + m.conditions.front()},
                       {"estimate", Number(m.lmm.beta[i])},
                       {"se", Number(m.lmm.se[i])},
                       {"t", Number(m.lmm.t[i])}});
    }
    j.update({{"model", "linear mixed model (REML)"},
              {"terms", terms},
              {"sd_participant", Number(m.lmm.sd1)},
              {"sd_item", Number(m.lmm.sd2)},
              {"sd_residual", Number(m.lmm.sd_residual)},
              {"reml_criterion", Number(m.lmm.reml_criterion)}});
    return j;
  }
  for (Eigen::Index k = 0; k < m.fit.beta.size(); ++k)
    terms.push_back({{"term", m.fit.names[static_cast<size_t>(k)] + " vs " + m.conditions.front()},
                     {"estimate", Number(m.fit.beta[k])},
                     {"se", Number(m.fit.se[k])},
                     {"z", Number(m.fit.z[k])},
                     {"p", Number(m.fit.p[k])}});
  json thresholds = json::array();
  for (Eigen::Index k = 0; k < m.fit.thresholds.size(); ++k)
    thresholds.push_back({{"between", std::to_string(m.lowest_point + k) + "|" +
                                          std::to_string(m.lowest_point + k + 1)},
                          {"estimate", Number(m.fit.thresholds[k])},
                          {"se", Number(m.fit.threshold_se[k])}});
  j.update({{"model", "cumulative link mixed model (logit, Laplace)"},
            {"terms", terms},
            {"thresholds", thresholds},
            {"sd_participant", Number(m.fit.sd1)},
            {"sd_item", Number(m.fit.sd2)},
            {"log_likelihood", Number(m.fit.log_likelihood)},
            {"converged", m.fit.converged}});
  return j;
}

json SubjectsJson(const std::vector<study::SubjectModelResult>& all) {
  json out = json::array();
  for (const study::SubjectModelResult& r : all) {
    json people = json::array();
    for (size_t i = 0; r.fitted && i < r.participants.size(); ++i)
      people.push_back(
          {{"participant", r.participants[i]},
           {"bias", Number(r.fit.bias[i].value)},
           {"bias_ci", {Number(r.fit.bias[i].ci_low), Number(r.fit.bias[i].ci_high)}},
           {"inconsistency", Number(r.fit.inconsistency[i].value)},
           {"inconsistency_ci",
            {Number(r.fit.inconsistency[i].ci_low), Number(r.fit.inconsistency[i].ci_high)}}});
    out.push_back({{"question", r.question}, {"fitted", r.fitted}, {"participants", people}});
  }
  return out;
}

}  // namespace

void WriteRatingsJson(const RatingsReportInput& in, const std::filesystem::path& dir) {
  const study::RatingsTable& t = *in.table;
  std::set<std::string> participants, items;
  for (const study::Rating& r : t.ratings) participants.insert(r.participant), items.insert(r.item);
  json models = json::array(), rejected = json::array(), consistency = json::array();
  for (const study::RatingsModel& m : in.models) models.push_back(ModelJson(m));
  for (const study::ObserverScreening& s : in.screening)
    if (s.rejected)
      rejected.push_back({{"question", s.question},
                          {"participant", s.participant},
                          {"rule", s.rule},
                          {"presentations", s.presentations},
                          {"above", s.above},
                          {"below", s.below}});
  for (const study::Consistency& c : in.consistency)
    consistency.push_back({{"question", c.question},
                           {"participant", c.participant},
                           {"cells", c.cells},
                           {"r", Number(c.r)},
                           {"mean_abs_difference", Number(c.mean_abs_difference)}});
  const json j{{"facestudy", kVersion},
               {"analysis", "ratings"},
               {"ratings", t.ratings.size()},
               {"participants", participants.size()},
               {"items", items.size()},
               {"questions", t.questions},
               {"conditions", t.conditions},
               {"reference", in.reference.empty() ? json(nullptr) : json(in.reference)},
               {"mos", MosJson(in.mos)},
               {"differences", MosJson(in.differences)},
               {"models", models},
               {"screening", {{"rejected", rejected}, {"left_out", in.screened_out}}},
               {"subject_model", SubjectsJson(in.subjects)},
               {"consistency", consistency}};
  WriteFileAtomically(dir / "results.json", j.dump(2) + "\n");
}

}  // namespace facestudy::report
