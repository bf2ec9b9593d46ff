#include "analysis/study/study_correlations.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "analysis/stats/tests.h"

namespace facestudy::study {

namespace {

const std::vector<std::string> kMetrics = {"duration_s", "head_speed_mm_s", "mesh_difference_mm"};

bool IsMetric(const std::string& name) {
  return std::find(kMetrics.begin(), kMetrics.end(), name) != kMetrics.end();
}

double MetricValue(const ExpressionMetrics& m, const std::string& name) {
  if (name == "duration_s") return m.duration_s;
  if (name == "head_speed_mm_s") return m.head_speed_mm_s;
  return m.mesh_difference_mm;
}

// The whole of `text` as a finite number, else NaN.
double NumberOf(const std::string& text) {
  if (text.empty()) return NAN;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(v) ? v : NAN;
}

// A participant's value of `name`: the number answered, or for "ITEM=LEVEL" 1 when the
// answer is LEVEL and 0 for another answer; NaN when unanswered or not a number.
double ParticipantValue(const ParticipantInfo& p, const std::string& name) {
  const size_t eq = name.find('=');
  if (eq == std::string::npos) return NumberOf(p.Answer(name));
  const std::string answer = p.Answer(name.substr(0, eq));
  if (answer.empty()) return NAN;
  return answer == name.substr(eq + 1) ? 1.0 : 0.0;
}

// How a correlation names a participant column: "gender=male" is "male".
std::string Label(const std::string& name) {
  const size_t eq = name.find('=');
  return eq == std::string::npos ? name : name.substr(eq + 1);
}

class Correlator {
 public:
  Correlator(const StudyTables& tables, StudyResults& R) : tables_(tables), R_(R) {
    const size_t P = R.participants.size(), E = R.expressions.size();
    for (size_t p = 0; p < P; ++p) {
      const ParticipantInfo* info = nullptr;
      for (const auto& q : tables.participants)
        if (q.participant == R.participants[p]) info = &q;
      if (!info && !tables.participants.empty())
        R.notes.push_back("participant " + R.participants[p] + " is not in the participants table");
      info_.push_back(info);
      double sum = 0;
      int n = 0;
      for (size_t e = 0; e < E; ++e) {
        const double v = R.preference(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(e));
        if (!std::isnan(v)) sum += v, ++n;
      }
      mean_.push_back(n ? sum / n : NAN);
    }
  }

  // The preference over items against a stimulus metric or a covariate of the set.
  void OverItems(const std::string& name) {
    std::vector<double> pref, value;
    for (size_t e = 0; e < R_.expressions.size(); ++e) {
      const std::string& item = R_.expressions[e];
      double v = NAN;
      if (IsMetric(name)) {
        const auto m =
            std::find_if(tables_.metrics.begin(), tables_.metrics.end(),
                         [&](const ExpressionMetrics& x) { return x.expression == item; });
        if (m == tables_.metrics.end()) {
          if (!tables_.metrics.empty()) Note("no metrics for expression " + item);
          continue;
        }
        v = MetricValue(*m, name);
      } else if (const auto c = tables_.covariates.item.find(name);
                 c != tables_.covariates.item.end() && c->second.count(item)) {
        v = c->second.at(item);
      }
      pref.push_back(R_.per_expression[e].mean), value.push_back(v);
    }
    Add("preference", name, pref, value, "item");
  }

  // A participant column against the mean preference, or against another column.
  void OverParticipants(const std::string& x, const std::string& y) {
    std::vector<double> a, b;
    for (size_t p = 0; p < info_.size(); ++p) {
      if (!info_[p]) continue;
      a.push_back(ParticipantValue(*info_[p], x));
      b.push_back(y.empty() ? mean_[p] : ParticipantValue(*info_[p], y));
    }
    if (y.empty())
      Add(Label(x), "preference", a, b, "participant");
    else
      Add(Label(x), Label(y), a, b, "participant");
  }

 private:
  void Note(const std::string& n) {
    if (std::find(R_.notes.begin(), R_.notes.end(), n) == R_.notes.end()) R_.notes.push_back(n);
  }

  void Add(const std::string& x, const std::string& y, const std::vector<double>& a,
           const std::vector<double>& b, const char* unit) {
    std::vector<double> xa, yb;
    for (size_t i = 0; i < a.size(); ++i)
      if (std::isfinite(a[i]) && std::isfinite(b[i])) xa.push_back(a[i]), yb.push_back(b[i]);
    if (xa.empty()) {  // no value: a correlation of n = 0 says nothing
      const std::string named = x == "preference" ? y : y == "preference" ? x : x + " and " + y;
      const std::string other = x == "preference" ? x : y == "preference" ? y : "each other";
      Note("no value of " + named + " for any " + unit + ": its correlation with " + other +
           " is left out");
      return;
    }
    const stats::Correlation c = stats::Pearson(xa, yb);
    R_.correlations.push_back(
        {x, y, c.n, c.r, c.p, c.ci_low, c.ci_high, stats::Spearman(xa, yb).r});
    if (!c.r && c.n >= 3)
      Note("correlation of " + x + " with " + y + " is undefined: a constant column");
  }

  const StudyTables& tables_;
  StudyResults& R_;
  std::vector<const ParticipantInfo*> info_;  // P, null where the table lacks one
  std::vector<double> mean_;                  // P, mean preference
};

// The participant columns correlated with the preference when nothing is declared: the
// questionnaire's number and scale items, or, without a questionnaire, every column
// whose answers are all numbers.
std::vector<std::string> NumericColumns(const StudyTables& tables) {
  std::vector<std::string> out;
  if (!tables.plan.questionnaire.empty()) {
    for (const auto& item : tables.plan.questionnaire)
      if (item.numeric()) out.push_back(item.id);
    return out;
  }
  for (const std::string& c : formats::ParticipantColumns(tables.participants)) {
    bool any = false, all = true;
    for (const auto& p : tables.participants) {
      const std::string v = p.Answer(c);
      if (v.empty()) continue;
      any = true, all &= std::isfinite(NumberOf(v));
    }
    if (any && all) out.push_back(c);
  }
  return out;
}

}  // namespace

void CorrelateStudy(const StudyTables& tables, StudyResults& R) {
  const size_t E = R.expressions.size();
  R.head_speed_mm_s.assign(E, NAN);
  for (size_t e = 0; e < E; ++e)
    for (const auto& m : tables.metrics)
      if (m.expression == R.expressions[e]) R.head_speed_mm_s[e] = m.head_speed_mm_s;
  Correlator c(tables, R);
  if (const auto& declared = tables.plan.correlations) {
    for (const CorrelationSpec& s : *declared) {
      const bool item_level = s.y.empty() && (IsMetric(s.x) || tables.covariates.item.count(s.x));
      if (item_level)
        c.OverItems(s.x);
      else
        c.OverParticipants(s.x, s.y);
    }
    return;
  }
  for (const std::string& m : kMetrics) {
    const bool any =
        std::any_of(tables.metrics.begin(), tables.metrics.end(),
                    [&](const ExpressionMetrics& x) { return std::isfinite(MetricValue(x, m)); });
    if (any) c.OverItems(m);
  }
  if (!tables.participants.empty())
    for (const std::string& column : NumericColumns(tables)) c.OverParticipants(column, "");
}

}  // namespace facestudy::study
