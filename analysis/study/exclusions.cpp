#include "analysis/study/exclusions.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include "facestudy/common/number_text.h"

namespace facestudy::study {

namespace {

// A rule's range of bounds: [lo, hi], lo open where `lo_open`; `words` says it.
struct BoundRange {
  const char* name;
  double lo, hi;
  bool lo_open;
  const char* words;
};

constexpr double kInf = HUGE_VAL;

constexpr BoundRange kRanges[] = {
    {"catch_correct_below", 0, 1, false, "must lie between 0 and 1 (a share of the catch trials)"},
    {"median_rt_below", 0, kInf, true, "must be a positive number of seconds"},
    {"one_side_above", 0.5, 1, false, "must lie between 0.5 and 1"},
    {"early_answers_above", 0, 1, false, "must lie between 0 and 1 (a share of the trials)"},
    {"focus_losses_above", 0, kInf, false, "must be a count of 0 or more"},
    {"dropped_refreshes_above", 0, 1, false, "must lie between 0 and 1 (a share of the trials)"},
    {"bt500_outside_above", 0, 1, false,
     "must lie between 0 and 1 (a share of the presentations; BT.500's is 0.05)"},
    {"hidden_reference_below_90_above", 0, 1, false,
     "must lie between 0 and 1 (a share of the items; BS.1534's is 0.15)"},
};

const BoundRange* RangeOf(const std::string& name) {
  for (const BoundRange& r : kRanges)
    if (name == r.name) return &r;
  return nullptr;
}

bool IsCatch(const Trial& t) {
  return t.catch_correct >= 0;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// The value of rule `name` for one participant's trials; nullopt without data for it.
std::optional<double> RuleValue(const std::string& name, const std::vector<const Trial*>& trials,
                                const std::map<std::string, double>& duration) {
  int n = 0, hits = 0;
  if (name == "catch_correct_below") {
    for (const Trial* t : trials)
      if (IsCatch(*t)) ++n, hits += t->catch_correct == 1;
  } else if (name == "median_rt_below") {
    std::vector<double> rt;
    for (const Trial* t : trials)
      if (!IsCatch(*t) && std::isfinite(t->rt_s)) rt.push_back(t->rt_s);
    if (rt.empty()) return std::nullopt;
    return Median(rt);
  } else if (name == "one_side_above") {
    for (const Trial* t : trials)
      if (!IsCatch(*t)) ++n, hits += t->response_left;
    if (n == 0) return std::nullopt;
    return static_cast<double>(std::max(hits, n - hits)) / n;
  } else if (name == "early_answers_above") {
    for (const Trial* t : trials) {
      const auto d = duration.find(t->expression);
      if (IsCatch(*t) || !std::isfinite(t->rt_s) || d == duration.end()) continue;
      ++n, hits += t->rt_s < d->second;
    }
  } else if (name == "focus_losses_above") {
    for (const Trial* t : trials)
      if (t->focus_lost >= 0) ++n, hits += t->focus_lost;
    if (n == 0) return std::nullopt;
    return hits;
  } else if (name == "dropped_refreshes_above") {
    for (const Trial* t : trials)
      if (t->refreshes_dropped >= 0) ++n, hits += t->refreshes_dropped > 0;
  }
  if (n == 0) return std::nullopt;
  return static_cast<double>(hits) / n;
}

bool Breaks(const std::string& name, double value, double bound) {
  const bool below = name.size() > 6 && name.compare(name.size() - 6, 6, "_below") == 0;
  return below ? value < bound : value > bound;
}

// The note for a rule nobody has data for.
std::string NoDataNote(const std::string& name) {
  const std::map<std::string, std::string> what{
      {"catch_correct_below", "no trial is a catch trial"},
      {"median_rt_below", "no trial records a response time"},
      {"one_side_above", "no trial records an answer"},
      {"early_answers_above", "no trial has both a response time and its item's clip duration"},
      {"focus_losses_above", "no trial records focus losses"},
      {"dropped_refreshes_above", "no trial records dropped refreshes"},
      {"bt500_outside_above", "no trial is rated (a rule of a rating study's screening)"},
      {"hidden_reference_below_90_above",
       "no trial is rated (a rule of a rating study's screening)"}};
  return what.at(name) + ": " + name + " excludes nobody";
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

}  // namespace

std::string CheckExclusionRule(const ExclusionRule& rule) {
  const BoundRange* r = RangeOf(rule.name);
  if (!r) {
    std::string known;
    for (const char* n : kExclusionRuleNames) known += std::string(known.empty() ? "" : ", ") + n;
    return "unknown rule '" + rule.name + "'; the rules are " + known;
  }
  const double b = rule.bound;
  const bool in = std::isfinite(b) && (r->lo_open ? b > r->lo : b >= r->lo) && b <= r->hi;
  if (in) return "";
  return rule.name + " " + r->words + " (it is " + ReportNumber("%g", b) + ")";
}

ExclusionResult ApplyExclusions(const StudyTables& tables,
                                const std::vector<ExclusionRule>& rules) {
  for (const ExclusionRule& r : rules)
    if (const std::string problem = CheckExclusionRule(r); !problem.empty())
      throw std::invalid_argument(problem);
  ExclusionResult out;
  // The rules read each trial once: the first question's row of a trial of several
  // (a further question's row copies the trial's counts, and its time runs from its own
  // prompt, over clips already playing).
  const std::string first = !tables.plan.questions.empty() ? tables.plan.questions.front().first
                            : tables.trials.empty()        ? std::string()
                                                           : tables.trials.front().question;
  std::vector<std::string> order;  // participants in trial order
  std::map<std::string, std::vector<const Trial*>> of;
  for (const Trial& t : tables.trials) {
    if (!of.count(t.participant)) order.push_back(t.participant);
    auto& v = of[t.participant];
    if (t.question.empty() || t.question == first) v.push_back(&t);
  }
  std::map<std::string, double> duration;
  for (const ExpressionMetrics& m : tables.metrics)
    if (std::isfinite(m.duration_s)) duration[m.expression] = m.duration_s;

  std::vector<std::string> notes;
  std::map<std::string, std::vector<Exclusion>> broken;  // participant -> rules broken
  for (const ExclusionRule& r : rules) {
    std::vector<std::string> lacking;
    for (const std::string& p : order) {
      const std::optional<double> v = RuleValue(r.name, of[p], duration);
      if (!v) {
        lacking.push_back(p);
        continue;
      }
      if (Breaks(r.name, *v, r.bound)) broken[p].push_back({p, r.name, *v, r.bound});
    }
    if (!order.empty() && lacking.size() == order.size())
      notes.push_back(NoDataNote(r.name));
    else if (!lacking.empty())
      notes.push_back(JoinNames(lacking) + (lacking.size() == 1 ? " has" : " have") +
                      " no data for " + r.name + ": it cannot exclude " +
                      (lacking.size() == 1 ? "that participant" : "them"));
  }

  std::set<std::string> excluded;
  for (const std::string& p : order) {
    const auto b = broken.find(p);
    if (b == broken.end()) continue;
    out.exclusions.insert(out.exclusions.end(), b->second.begin(), b->second.end());
    out.excluded.push_back(p);
    excluded.insert(p);
  }
  out.participants_before = static_cast<int>(order.size());
  out.participants_after = out.participants_before - static_cast<int>(out.excluded.size());

  out.kept = tables;
  out.kept.trials.clear();
  std::set<std::pair<std::string, int>> catches;  // a trial of several questions is one
  for (const Trial& t : tables.trials) {
    if (IsCatch(t))
      catches.insert({t.participant, t.trial});
    else if (!excluded.count(t.participant))
      out.kept.trials.push_back(t);
  }
  out.catch_trials = static_cast<int>(catches.size());
  std::erase_if(out.kept.participants,
                [&](const ParticipantInfo& p) { return excluded.count(p.participant) > 0; });
  out.notes = std::move(notes);
  return out;
}

std::string AnalysedCountsText(const std::vector<Trial>& trials, const ExclusionResult* exclusion,
                               size_t expressions, size_t blocks) {
  std::set<std::string> stored_people, kept_people;
  std::vector<Trial> kept;
  for (const Trial& t : trials) {
    stored_people.insert(t.participant);
    if (exclusion &&
        (t.catch_correct >= 0 ||
         std::count(exclusion->excluded.begin(), exclusion->excluded.end(), t.participant) > 0))
      continue;
    kept.push_back(t), kept_people.insert(t.participant);
  }
  std::string s = std::to_string(formats::CountTrials(kept)) + " trials, " +
                  std::to_string(kept_people.size()) + " participants, " +
                  std::to_string(expressions) + " expressions, " + std::to_string(blocks) +
                  " blocks";
  if (!exclusion || (exclusion->catch_trials == 0 && exclusion->excluded.empty())) return s;
  std::vector<std::string> parts;
  if (exclusion->catch_trials > 0)
    parts.push_back(std::to_string(exclusion->catch_trials) + " catch trial" +
                    (exclusion->catch_trials == 1 ? "" : "s") + " left out");
  if (!exclusion->excluded.empty())
    parts.push_back(std::to_string(exclusion->excluded.size()) + " participant" +
                    (exclusion->excluded.size() == 1 ? "" : "s") + " excluded");
  s += " (of " + std::to_string(formats::CountTrials(trials)) + " trials and " +
       std::to_string(stored_people.size()) + " participants stored: " + parts.front();
  for (size_t k = 1; k < parts.size(); ++k) s += ", " + parts[k];
  return s + ")";
}

}  // namespace facestudy::study
