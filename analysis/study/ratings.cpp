#include "analysis/study/ratings.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"

namespace facestudy::study {

namespace fs = std::filesystem;

namespace {

void AddOnce(std::vector<std::string>& list, const std::string& name) {
  if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
}

// The mean, sd and Student t 95 % interval of `x` (NaN interval for fewer than 2).
Mos Interval(const std::vector<double>& x) {
  Mos m;
  m.participants = static_cast<int>(x.size());
  double sum = 0;
  for (double v : x) sum += v;
  m.mean = x.empty() ? std::nan("") : sum / static_cast<double>(x.size());
  double ss = 0;
  for (double v : x) ss += (v - m.mean) * (v - m.mean);
  m.sd = x.size() < 2 ? std::nan("") : std::sqrt(ss / static_cast<double>(x.size() - 1));
  m.ci_low = m.ci_high = std::nan("");
  if (x.size() >= 2) {
    const double df = static_cast<double>(x.size() - 1);
    const double q = boost::math::quantile(boost::math::students_t(df), 0.975);
    const double half = q * m.sd / std::sqrt(static_cast<double>(x.size()));
    m.ci_low = m.mean - half, m.ci_high = m.mean + half;
  }
  return m;
}

// Each participant's mean of the ratings that `keep` selects, in participants' order.
std::vector<double> ParticipantMeans(const RatingsTable& t,
                                     const std::function<bool(const Rating&)>& keep) {
  std::map<std::string, std::pair<double, int>> by;
  std::vector<std::string> order;
  for (const Rating& r : t.ratings)
    if (keep(r)) {
      auto& [sum, n] = by[r.participant];
      if (n == 0) order.push_back(r.participant);
      sum += r.value, ++n;
    }
  std::vector<double> out;
  for (const std::string& p : order) out.push_back(by[p].first / by[p].second);
  return out;
}

std::string Num(double v, const char* format = "%.6g") {
  if (!std::isfinite(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

// A question's data as the model takes it, or why it cannot.
RatingsModel ModelInput(const RatingsTable& t, const std::string& q, stats::OrdinalData& d) {
  RatingsModel m;
  m.question = q;
  m.conditions = t.conditions;
  double lo = 1e300, hi = -1e300;
  std::map<std::string, int> participants, items;
  for (const Rating& r : t.ratings) {
    if (r.question != q) continue;
    if (r.value != std::round(r.value))
      m.not_fitted = "the ratings are not whole points (a slider's)";
    lo = std::min(lo, r.value), hi = std::max(hi, r.value);
    participants.emplace(r.participant, static_cast<int>(participants.size()));
    items.emplace(r.item, static_cast<int>(items.size()));
  }
  if (participants.size() < 2) {  // participant intercepts of one level: nothing to fit
    m.not_fitted = participants.empty()
                       ? "no ratings are left to fit (the screening rejected every observer)"
                       : "the ratings are one participant's: a mixed model needs two or more";
    return m;
  }
  if (m.not_fitted.empty() && hi - lo < 1) m.not_fitted = "every rating is the same point";
  if (m.not_fitted.empty() && hi - lo > 100) m.not_fitted = "the ratings span more than 101 points";
  if (!m.not_fitted.empty()) return m;
  m.lowest_point = static_cast<int>(lo), m.points = static_cast<int>(hi - lo) + 1;
  d.categories = m.points;
  d.levels1 = static_cast<int>(participants.size()), d.levels2 = static_cast<int>(items.size());
  for (size_t c = 1; c < t.conditions.size(); ++c) d.x_names.push_back(t.conditions[c]);
  std::vector<double> rows;
  for (const Rating& r : t.ratings) {
    if (r.question != q) continue;
    d.y.push_back(static_cast<int>(r.value) - m.lowest_point + 1);
    d.group1.push_back(participants.at(r.participant)), d.group2.push_back(items.at(r.item));
    for (size_t c = 1; c < t.conditions.size(); ++c) rows.push_back(r.condition == t.conditions[c]);
  }
  d.X = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      rows.data(), static_cast<Eigen::Index>(d.y.size()),
      static_cast<Eigen::Index>(t.conditions.size()) - 1);
  m.participants = d.levels1, m.items = d.levels2, m.ratings = static_cast<int>(d.y.size());
  return m;
}

// A question's ratings as the linear model takes them: X = [1, condition dummies].
stats::LmmData LinearInput(const RatingsTable& t, const std::string& q, RatingsModel& m) {
  stats::LmmData d;
  std::map<std::string, int> participants, items;
  std::vector<double> y, rows;
  d.x_names.push_back("intercept");
  for (size_t c = 1; c < t.conditions.size(); ++c) d.x_names.push_back(t.conditions[c]);
  for (const Rating& r : t.ratings) {
    if (r.question != q) continue;
    const int a =
        participants.emplace(r.participant, static_cast<int>(participants.size())).first->second;
    const int e = items.emplace(r.item, static_cast<int>(items.size())).first->second;
    y.push_back(r.value), d.group1.push_back(a), d.group2.push_back(e), rows.push_back(1);
    for (size_t c = 1; c < t.conditions.size(); ++c) rows.push_back(r.condition == t.conditions[c]);
  }
  d.levels1 = static_cast<int>(participants.size()), d.levels2 = static_cast<int>(items.size());
  d.y = Eigen::Map<Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
  d.X = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      rows.data(), static_cast<Eigen::Index>(y.size()),
      static_cast<Eigen::Index>(t.conditions.size()));
  m.participants = d.levels1, m.items = d.levels2, m.ratings = static_cast<int>(y.size());
  return d;
}

}  // namespace

RatingsTable ReadRatings(const fs::path& path) {
  const CsvTable c = ReadCsvTable(path);
  c.Require({"participant", "item", "condition", "rating"});
  RatingsTable t;
  t.file = c.file;
  const int p = c.Column("participant"), i = c.Column("item"), k = c.Column("condition"),
            q = c.Column("question"), b = c.Column("block");
  for (size_t r = 0; r < c.rows.size(); ++r) {
    Rating x;
    x.participant = c.rows[r][static_cast<size_t>(p)];
    x.item = c.rows[r][static_cast<size_t>(i)];
    x.condition = c.rows[r][static_cast<size_t>(k)];
    x.question = q >= 0 && !c.rows[r][static_cast<size_t>(q)].empty()
                     ? c.rows[r][static_cast<size_t>(q)]
                     : "rating";
    x.line = c.lines[r];
    for (const auto& [name, v] : {std::pair("participant", &x.participant),
                                  std::pair("item", &x.item), std::pair("condition", &x.condition)})
      if (v->empty()) throw InputError(c.file, x.line, std::string(name) + " is empty");
    x.value = CsvNumber(c.rows[r][static_cast<size_t>(c.Column("rating"))], c, r, "rating");
    if (b >= 0 && !c.rows[r][static_cast<size_t>(b)].empty()) {
      const double block = CsvNumber(c.rows[r][static_cast<size_t>(b)], c, r, "block");
      if (block != std::round(block) || block < 1 || block > 1e6)
        throw InputError(c.file, x.line, "block must be a whole number from 1");
      x.block = static_cast<int>(block);
    }
    AddOnce(t.questions, x.question), AddOnce(t.conditions, x.condition);
    t.ratings.push_back(std::move(x));
  }
  if (t.ratings.empty()) throw InputError(c.file, 1, "holds no ratings");
  if (t.conditions.size() < 2)
    throw InputError(
        c.file, 1,
        "rates one condition only (" + t.conditions.front() + "): a comparison needs two or more");
  return t;
}

std::vector<Mos> MeanOpinionScores(const RatingsTable& t) {
  std::vector<Mos> out;
  for (const std::string& q : t.questions) {
    std::vector<std::string> items;
    for (const Rating& r : t.ratings)
      if (r.question == q) AddOnce(items, r.item);
    for (const std::string& c : t.conditions) {
      Mos m = Interval(ParticipantMeans(
          t, [&](const Rating& r) { return r.question == q && r.condition == c; }));
      m.question = q, m.condition = c;
      if (m.participants > 0) out.push_back(m);
    }
    for (const std::string& item : items)
      for (const std::string& c : t.conditions) {
        Mos m = Interval(ParticipantMeans(t, [&](const Rating& r) {
          return r.question == q && r.condition == c && r.item == item;
        }));
        m.question = q, m.condition = c, m.item = item;
        if (m.participants > 0) out.push_back(m);
      }
  }
  return out;
}

std::vector<Mos> DifferencesToReference(const RatingsTable& t, const std::string& reference) {
  std::vector<Mos> out;
  for (const std::string& q : t.questions) {
    // participant -> item -> condition -> (sum, n)
    std::map<std::string, std::map<std::string, std::map<std::string, std::pair<double, int>>>> v;
    std::vector<std::string> order;
    for (const Rating& r : t.ratings) {
      if (r.question != q) continue;
      auto& per = v[r.participant];
      if (per.empty()) order.push_back(r.participant);
      auto& [sum, n] = per[r.item][r.condition];
      sum += r.value, ++n;
    }
    for (const std::string& c : t.conditions) {
      if (c == reference) continue;
      std::vector<double> means;
      for (const std::string& p : order) {
        double sum = 0;
        int n = 0;
        for (const auto& [item, by] : v[p]) {
          const auto a = by.find(c), b = by.find(reference);
          if (a == by.end() || b == by.end()) continue;
          sum += a->second.first / a->second.second - b->second.first / b->second.second, ++n;
        }
        if (n > 0) means.push_back(sum / n);
      }
      Mos m = Interval(means);
      m.question = q, m.condition = c;
      if (m.participants > 0) out.push_back(m);
    }
  }
  return out;
}

std::string WriteDifferences(const std::vector<Mos>& differences, const std::string& reference,
                             const fs::path& dir) {
  std::vector<std::vector<std::string>> rows{
      {"question", "condition", "participants", "difference", "sd", "ci_low", "ci_high"}};
  std::string md = "\n## Differences to the reference (" + reference +
                   ")\n\nEach participant's mean over items of the condition's rating less "
                   "the reference's, with 95 % intervals.\n\n| question | condition | "
                   "difference | 95 % interval |\n|---|---|---|---|\n";
  for (const Mos& m : differences) {
    rows.push_back({m.question, m.condition, std::to_string(m.participants), Num(m.mean), Num(m.sd),
                    Num(m.ci_low), Num(m.ci_high)});
    md += "| " + m.question + " | " + m.condition + " | " + Num(m.mean, "%.2f") + " | " +
          Num(m.ci_low, "%.2f") + " to " + Num(m.ci_high, "%.2f") + " |\n";
  }
  WriteFileAtomically(dir / "mos_differences.csv", FormatCsv(rows));
  return md;
}

std::vector<RatingsModel> FitRatingModels(const RatingsTable& t) {
  std::vector<RatingsModel> out;
  for (const std::string& q : t.questions) {
    stats::OrdinalData d;
    RatingsModel m = ModelInput(t, q, d);
    if (m.not_fitted.empty()) {
      m.fit = stats::FitClmm(d);
      m.fitted = true;
    } else if (m.not_fitted.rfind("the ratings are not whole", 0) == 0 ||
               m.not_fitted.rfind("the ratings span", 0) == 0) {
      m.lmm = stats::FitLmm(LinearInput(t, q, m));
      m.fitted = m.linear = true;
      m.not_fitted.clear();
    }
    out.push_back(std::move(m));
  }
  return out;
}

namespace {

using Rows = std::vector<std::vector<std::string>>;

// A model's rows of model.csv, its part of ratings.md and of the console's text.
void OrdinalSection(const RatingsModel& r, Rows& model, std::string& md, std::string& text) {
  const std::string& q = r.question;
  md +=
      "\nCumulative link mixed model (logit; random intercepts for participant and item; "
      "Laplace), against " +
      r.conditions.front() + ", on " + std::to_string(r.points) +
      " points (a positive estimate: rated higher than " + r.conditions.front() +
      "; log odds):\n\n| term | estimate | SE | z | p |\n|---|---|---|---|---|\n";
  for (Eigen::Index j = 0; j < r.fit.thresholds.size(); ++j) {
    const std::string term = "threshold " + std::to_string(r.lowest_point + j) + "|" +
                             std::to_string(r.lowest_point + j + 1);
    model.push_back({q, term, Num(r.fit.thresholds[j]), Num(r.fit.threshold_se[j]), "", ""});
  }
  for (Eigen::Index j = 0; j < r.fit.beta.size(); ++j) {
    const std::string term = r.fit.names[static_cast<size_t>(j)] + " vs " + r.conditions.front();
    model.push_back(
        {q, term, Num(r.fit.beta[j]), Num(r.fit.se[j]), Num(r.fit.z[j]), Num(r.fit.p[j])});
    md += "| " + term + " | " + Num(r.fit.beta[j], "%.3f") + " | " + Num(r.fit.se[j], "%.3f") +
          " | " + Num(r.fit.z[j], "%.2f") + " | " + Num(r.fit.p[j], "%.3g") + " |\n";
    text += "  " + term + ": " + Num(r.fit.beta[j], "%.3f") +
            (std::isfinite(r.fit.se[j])
                 ? " (SE " + Num(r.fit.se[j], "%.3f") + ", p " + Num(r.fit.p[j], "%.3g") + ")"
                 : " (no standard error: the model's curvature is flat)") +
            "\n";
  }
  model.push_back({q, "sd participant", Num(r.fit.sd1), "", "", ""});
  model.push_back({q, "sd item", Num(r.fit.sd2), "", "", ""});
  md += "\nParticipants' sd " + Num(r.fit.sd1, "%.3f") + ", items' sd " + Num(r.fit.sd2, "%.3f") +
        " (logit scale); log-likelihood " + Num(r.fit.log_likelihood, "%.3f") +
        (r.fit.converged ? "" : "; **the optimiser did not converge**") + ".\n";
}

void LinearSection(const RatingsModel& r, Rows& model, std::string& md, std::string& text) {
  const std::string& q = r.question;
  const stats::LmmFit& f = r.lmm;
  md += "\nLinear mixed model (REML; random intercepts for participant and item), against " +
        r.conditions.front() +
        ", in the ratings' unit:\n\n| term | estimate | SE | t |\n"
        "|---|---|---|---|\n";
  for (Eigen::Index j = 0; j < f.beta.size(); ++j) {
    const std::string term = j == 0
                                 ? r.conditions.front() + " (intercept)"
                                 : f.names[static_cast<size_t>(j)] + " vs " + r.conditions.front();
    model.push_back({q, term, Num(f.beta[j]), Num(f.se[j]), Num(f.t[j]), ""});
    md += "| " + term + " | " + Num(f.beta[j], "%.3f") + " | " + Num(f.se[j], "%.3f") + " | " +
          Num(f.t[j], "%.2f") + " |\n";
    if (j > 0)
      text += "  " + term + ": " + Num(f.beta[j], "%.3f") + " (SE " + Num(f.se[j], "%.3f") + ")\n";
  }
  model.push_back({q, "sd participant", Num(f.sd1), "", "", ""});
  model.push_back({q, "sd item", Num(f.sd2), "", "", ""});
  model.push_back({q, "sd residual", Num(f.sd_residual), "", "", ""});
  md += "\nParticipants' sd " + Num(f.sd1, "%.3f") + ", items' sd " + Num(f.sd2, "%.3f") +
        ", residual sd " + Num(f.sd_residual, "%.3f") + "; REML criterion " +
        Num(f.reml_criterion, "%.3f") +
        (f.converged ? "" : "; **the optimiser did not converge**") + ".\n";
}

void ModelSection(const RatingsModel& r, Rows& model, std::string& md, std::string& text) {
  if (!r.fitted) {
    md += "\nNo model: " + r.not_fitted + ".\n";
    text += "  no model: " + r.not_fitted + "\n";
  } else if (r.linear)
    LinearSection(r, model, md, text);
  else
    OrdinalSection(r, model, md, text);
}

}  // namespace

std::string WriteRatingsResults(const RatingsTable& t, const std::vector<Mos>& mos,
                                const std::vector<RatingsModel>& models, const fs::path& dir,
                                const std::string& more_md) {
  std::vector<std::vector<std::string>> by_condition{
      {"question", "condition", "participants", "mos", "sd", "ci_low", "ci_high"}},
      by_item{{"question", "item", "condition", "participants", "mos", "sd", "ci_low", "ci_high"}};
  std::string md = "# Ratings: " + t.file +
                   "\n\nMean opinion scores with 95 % intervals "
                   "(Student t over participants, each participant's mean first).\n";
  for (const Mos& m : mos) {
    std::vector<std::string> row{m.question,    m.condition, std::to_string(m.participants),
                                 Num(m.mean),   Num(m.sd),   Num(m.ci_low),
                                 Num(m.ci_high)};
    if (m.item.empty()) {
      by_condition.push_back(row);
    } else {
      row.insert(row.begin() + 1, m.item);
      by_item.push_back(row);
    }
  }
  std::vector<std::vector<std::string>> model{{"question", "term", "estimate", "se", "z", "p"}};
  std::string text;
  for (const std::string& q : t.questions) {
    md +=
        "\n## " + q + "\n\n| condition | participants | MOS | 95 % interval |\n|---|---|---|---|\n";
    text += q + ":";
    for (const Mos& m : mos)
      if (m.question == q && m.item.empty()) {
        const bool one = !std::isfinite(m.ci_low);  // one participant: no interval
        md += "| " + m.condition + " | " + std::to_string(m.participants) + " | " +
              Num(m.mean, "%.2f") + " | " +
              (one ? "n/a" : Num(m.ci_low, "%.2f") + " to " + Num(m.ci_high, "%.2f")) + " |\n";
        text += " " + m.condition + " " + Num(m.mean, "%.2f") +
                (one ? " [no interval: one participant]"
                     : " [" + Num(m.ci_low, "%.2f") + ", " + Num(m.ci_high, "%.2f") + "]");
      }
    text += "\n";
    for (const RatingsModel& r : models)
      if (r.question == q) ModelSection(r, model, md, text);
  }
  WriteFileAtomically(dir / "mos.csv", FormatCsv(by_condition));
  WriteFileAtomically(dir / "mos_items.csv", FormatCsv(by_item));
  WriteFileAtomically(dir / "model.csv", FormatCsv(model));
  WriteFileAtomically(dir / "ratings.md", md + more_md);
  return text;
}

}  // namespace facestudy::study
