#include "analysis/study/rating_subjects.h"

#include <cstdio>
#include <map>
#include <stdexcept>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"

namespace facestudy::study {

namespace {

int IndexOf(std::map<std::string, int>& index, std::vector<std::string>& names,
            const std::string& n) {
  const auto [it, added] = index.emplace(n, static_cast<int>(names.size()));
  if (added) names.push_back(n);
  return it->second;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string Interval(const stats::Estimate& e) {
  return Num(e.value) + " [" + Num(e.ci_low) + ", " + Num(e.ci_high) + "]";
}

SubjectModelResult FitOne(const RatingsTable& t, const std::string& question) {
  SubjectModelResult r;
  r.question = question;
  std::map<std::string, int> participant, stimulus_index;
  std::vector<std::string> stimulus_names;
  std::vector<stats::SubjectRating> data;
  for (const Rating& x : t.ratings) {
    if (x.question != question) continue;
    const int s = IndexOf(stimulus_index, stimulus_names, x.item + '\x1f' + x.condition);
    if (s == static_cast<int>(r.stimuli.size())) r.stimuli.push_back({x.item, x.condition});
    data.push_back({IndexOf(participant, r.participants, x.participant), s, x.value});
  }
  try {
    r.fit = stats::FitSubjectModel(data, static_cast<int>(r.participants.size()),
                                   static_cast<int>(r.stimuli.size()));
    r.fitted = r.fit.converged;
    if (!r.fitted) r.not_fitted = "the maximum likelihood fit did not converge";
  } catch (const std::invalid_argument&) {
    r.not_fitted = "it needs at least 2 participants with 2 ratings each";
  }
  return r;
}

}  // namespace

std::vector<SubjectModelResult> FitSubjectModels(const RatingsTable& t) {
  std::vector<SubjectModelResult> out;
  for (const std::string& q : t.questions) out.push_back(FitOne(t, q));
  return out;
}

std::string WriteSubjectModels(const std::vector<SubjectModelResult>& results,
                               const std::filesystem::path& dir) {
  std::vector<std::vector<std::string>> rows{{"question", "parameter", "participant", "item",
                                              "condition", "estimate", "se", "ci_low", "ci_high"}};
  auto add = [&rows](const std::string& q, const char* what, const std::string& p,
                     const std::string& item, const std::string& c, const stats::Estimate& e) {
    rows.push_back({q, what, p, item, c, Num(e.value), Num(e.se), Num(e.ci_low), Num(e.ci_high)});
  };
  std::string md = "\n## The observers (ITU-T P.913's subject model)\n";
  for (const SubjectModelResult& r : results) {
    md += "\n### " + r.question + "\n\n";
    if (!r.fitted) {
      md += "Not fitted: " + r.not_fitted + ".\n";
      continue;
    }
    for (size_t j = 0; j < r.stimuli.size(); ++j)
      add(r.question, "quality", "", r.stimuli[j].first, r.stimuli[j].second, r.fit.quality[j]);
    md +=
        "Each rating is the clip's quality shifted by the participant's bias, with noise of the "
        "participant's inconsistency (Li et al. 2020; maximum likelihood, 95 % intervals; the "
        "biases sum to 0; each clip's quality is in subject_model.csv).\n\n"
        "| participant | bias | inconsistency (sd) |\n|---|---|---|\n";
    for (size_t i = 0; i < r.participants.size(); ++i) {
      add(r.question, "bias", r.participants[i], "", "", r.fit.bias[i]);
      add(r.question, "inconsistency", r.participants[i], "", "", r.fit.inconsistency[i]);
      md += "| " + r.participants[i] + " | " + Interval(r.fit.bias[i]) + " | " +
            Interval(r.fit.inconsistency[i]) + " |\n";
    }
  }
  WriteFileAtomically(dir / "subject_model.csv", FormatCsv(rows));
  return md;
}

}  // namespace facestudy::study
