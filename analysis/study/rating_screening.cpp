#include "analysis/study/rating_screening.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/formats/study_tables.h"

namespace facestudy::study {

std::vector<ObserverScreening> ScreenObserversBt500(const RatingsTable& t, double bound) {
  std::vector<ObserverScreening> out;
  for (const std::string& q : t.questions) {
    // presentation -> observer -> (sum, n); observers in the order first named
    std::map<std::pair<std::string, std::string>, std::map<std::string, std::pair<double, int>>>
        scores;
    std::vector<std::string> observers;
    std::set<std::string> seen;
    for (const Rating& r : t.ratings) {
      if (r.question != q) continue;
      auto& [sum, n] = scores[{r.item, r.condition}][r.participant];
      sum += r.value, ++n;
      if (seen.insert(r.participant).second) observers.push_back(r.participant);
    }
    std::map<std::string, ObserverScreening> by;
    for (const std::string& o : observers) by[o] = {"BT.500", q, o, 0, 0, 0, false};
    for (const auto& [presentation, per] : scores) {
      if (per.size() < 3) continue;
      double m1 = 0;
      for (const auto& [o, s] : per) m1 += s.first / s.second;
      m1 /= static_cast<double>(per.size());
      double m2 = 0, m4 = 0;
      for (const auto& [o, s] : per) {
        const double d = s.first / s.second - m1;
        m2 += d * d, m4 += d * d * d * d;
      }
      m2 /= static_cast<double>(per.size()), m4 /= static_cast<double>(per.size());
      const double sd =
          std::sqrt(m2 * static_cast<double>(per.size()) / static_cast<double>(per.size() - 1));
      const double beta2 = m2 > 0 ? m4 / (m2 * m2) : 3;
      const double limit = (beta2 >= 2 && beta2 <= 4 ? 2.0 : std::sqrt(20.0)) * sd;
      for (const auto& [o, s] : per) {
        const double u = s.first / s.second;
        ObserverScreening& x = by[o];
        ++x.presentations;
        if (sd > 0 && u >= m1 + limit) ++x.above;
        if (sd > 0 && u <= m1 - limit) ++x.below;
      }
    }
    for (const std::string& o : observers) {
      ObserverScreening& x = by[o];
      const int pq = x.above + x.below;
      x.rejected = x.presentations > 0 && pq > bound * x.presentations &&
                   std::abs(static_cast<double>(x.above - x.below) / pq) < 0.3;
      out.push_back(x);
    }
  }
  return out;
}

std::vector<ObserverScreening> ScreenObserversMushra(const RatingsTable& t,
                                                     const std::string& reference, double bound) {
  std::vector<ObserverScreening> out;
  for (const std::string& q : t.questions) {
    // observer -> item -> (sum, n) of the reference's ratings
    std::map<std::string, std::map<std::string, std::pair<double, int>>> ref;
    std::vector<std::string> observers;
    for (const Rating& r : t.ratings) {
      if (r.question != q || r.condition != reference) continue;
      auto& per = ref[r.participant];
      if (per.empty()) observers.push_back(r.participant);
      per[r.item].first += r.value, ++per[r.item].second;
    }
    for (const std::string& o : observers) {
      ObserverScreening x{"MUSHRA", q, o, 0, 0, 0, false};
      for (const auto& [item, s] : ref[o]) {
        ++x.presentations;
        x.below += s.first / s.second < 90;
      }
      x.rejected = x.below > bound * x.presentations;
      out.push_back(x);
    }
  }
  return out;
}

std::string WriteScreening(const std::vector<ObserverScreening>& s, bool applied,
                           const std::filesystem::path& dir) {
  std::vector<std::vector<std::string>> rows{
      {"rule", "question", "participant", "presentations", "above", "below", "rejected"}};
  std::string who;
  int rejected = 0;  // observers, each once whatever rules reject them
  std::set<std::pair<std::string, std::string>> once;
  for (const ObserverScreening& x : s) {
    rows.push_back({x.rule, x.question, x.participant, std::to_string(x.presentations),
                    std::to_string(x.above), std::to_string(x.below), x.rejected ? "1" : "0"});
    if (!x.rejected) continue;
    rejected += once.insert({x.question, x.participant}).second;
    who += std::string(who.empty() ? "" : ", ") + x.participant + " (" + x.question + ": " +
           (x.rule == "MUSHRA"
                ? "the hidden reference below 90 in " + std::to_string(x.below) + " of " +
                      std::to_string(x.presentations) + " items, MUSHRA's rule"
                : std::to_string(x.above + x.below) + " of " + std::to_string(x.presentations) +
                      " presentations outside the limits, BT.500's rule") +
           ")";
  }
  WriteFileAtomically(dir / "screening.csv", FormatCsv(rows));
  std::string md = "\n## Observer screening\n\n";
  if (rejected == 0) return md + "No observer is rejected.\n";
  return md + std::to_string(rejected) + " observer" + (rejected == 1 ? "" : "s") +
         " rejected: " + who +
         (applied ? "; left out of the scores and the model above.\n"
                  : "; kept (--no-exclusions).\n");
}

RatingsTable WithoutRejected(const RatingsTable& t, const std::vector<ObserverScreening>& s) {
  std::set<std::pair<std::string, std::string>> rejected;
  for (const ObserverScreening& x : s)
    if (x.rejected) rejected.insert({x.question, x.participant});
  RatingsTable out = t;
  out.ratings.clear();
  for (const Rating& r : t.ratings)
    if (!rejected.count({r.question, r.participant})) out.ratings.push_back(r);
  return out;
}

std::vector<ObserverScreening> ScreenObservers(const RatingsTable& t,
                                               const std::string& reference) {
  std::vector<ExclusionRule> rules = t.rules;
  if (rules.empty()) {  // none declared: both at their standards, MUSHRA's where it applies
    rules.push_back({kBt500Rule, 0.05, 0});
    double lo = 1e300, hi = -1e300;
    for (const Rating& r : t.ratings) lo = std::min(lo, r.value), hi = std::max(hi, r.value);
    if (!reference.empty() && lo >= 0 && hi <= 100 && hi - lo > 10)
      rules.push_back({kMushraRule, 0.15, 0});
  }
  std::vector<ObserverScreening> out;
  for (const ExclusionRule& rule : rules) {
    if (rule.name == kMushraRule && reference.empty()) continue;  // no hidden reference
    std::vector<ObserverScreening> s = rule.name == kMushraRule
                                           ? ScreenObserversMushra(t, reference, rule.bound)
                                           : ScreenObserversBt500(t, rule.bound);
    for (ObserverScreening& x : s) x.bound = rule.bound;
    out.insert(out.end(), s.begin(), s.end());
  }
  return out;
}

std::vector<std::vector<std::string>> ScreeningExclusionRows(
    const std::vector<ObserverScreening>& s) {
  std::vector<std::vector<std::string>> rows{{"participant", "rule", "value", "bound"}};
  for (const ObserverScreening& x : s)
    if (x.rejected)
      rows.push_back({x.participant, x.rule == "MUSHRA" ? kMushraRule : kBt500Rule,
                      formats::FormatNumber(static_cast<double>(x.above + x.below) /
                                            std::max(1, x.presentations)),
                      formats::FormatNumber(x.bound)});
  return rows;
}

}  // namespace facestudy::study
