#include "analysis/study/rating_consistency.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/number_text.h"

namespace facestudy::study {

namespace {

double Pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  if (n < 3) return std::nan("");
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; ++i) mx += x[i] / n, my += y[i] / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < n; ++i)
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx),
        syy += (y[i] - my) * (y[i] - my);
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : std::nan("");
}

std::string Num(double v, const char* format) {
  return std::isfinite(v) ? ReportNumber(format, v) : "";
}

}  // namespace

std::vector<Consistency> RatingConsistency(const RatingsTable& t) {
  std::vector<Consistency> out;
  for (const std::string& q : t.questions) {
    std::vector<std::string> order;  // participants as first named
    // participant -> (item, condition) -> (block, place in the table, value)
    std::map<std::string, std::map<std::pair<std::string, std::string>,
                                   std::vector<std::tuple<int, size_t, double>>>>
        cells;
    for (size_t k = 0; k < t.ratings.size(); ++k) {
      const Rating& r = t.ratings[k];
      if (r.question != q) continue;
      if (!cells.count(r.participant)) order.push_back(r.participant);
      cells[r.participant][{r.item, r.condition}].emplace_back(r.block, k, r.value);
    }
    for (const std::string& p : order) {
      std::vector<double> first, second;
      for (auto& [cell, seen] : cells[p]) {
        if (seen.size() < 2) continue;
        std::sort(seen.begin(), seen.end());
        first.push_back(std::get<2>(seen[0])), second.push_back(std::get<2>(seen[1]));
      }
      if (first.empty()) continue;
      Consistency c{q, p, static_cast<int>(first.size()), Pearson(first, second), 0};
      for (size_t i = 0; i < first.size(); ++i)
        c.mean_abs_difference += std::fabs(first[i] - second[i]) / first.size();
      out.push_back(c);
    }
  }
  return out;
}

std::string WriteConsistency(const std::vector<Consistency>& c, const std::filesystem::path& dir) {
  if (c.empty()) return "";
  std::vector<std::vector<std::string>> rows{
      {"question", "participant", "cells", "r", "mean_abs_difference"}};
  std::string md =
      "\n## Consistency over repeated blocks\n\nEach participant's first and second rating of "
      "the same clip: Pearson's r over the clips rated twice (empty for fewer than 3, or "
      "ratings that do not vary) and their mean absolute difference.\n\n| question | "
      "participant | clips | r | mean absolute difference |\n|---|---|---|---|---|\n";
  for (const Consistency& x : c) {
    rows.push_back({x.question, x.participant, std::to_string(x.cells), Num(x.r, "%.6g"),
                    Num(x.mean_abs_difference, "%.6g")});
    md += "| " + x.question + " | " + x.participant + " | " + std::to_string(x.cells) + " | " +
          Num(x.r, "%.2f") + " | " + Num(x.mean_abs_difference, "%.2f") + " |\n";
  }
  WriteFileAtomically(dir / "consistency.csv", FormatCsv(rows));
  return md;
}

std::string ConsistencySummary(const std::vector<Consistency>& c) {
  std::vector<std::string> questions;
  for (const Consistency& x : c)
    if (std::find(questions.begin(), questions.end(), x.question) == questions.end())
      questions.push_back(x.question);
  std::string out;
  for (const std::string& q : questions) {
    std::vector<double> r;
    int people = 0;
    for (const Consistency& x : c)
      if (x.question == q) {
        ++people;
        if (std::isfinite(x.r)) r.push_back(x.r);
      }
    std::sort(r.begin(), r.end());
    const std::string median =
        r.empty()
            ? "no r (too few clips rated twice)"
            : "median r " + ReportNumber("%.2f", r.size() % 2
                                                     ? r[r.size() / 2]
                                                     : (r[r.size() / 2 - 1] + r[r.size() / 2]) / 2);
    out += (out.empty() ? "" : "; ") + (questions.size() > 1 ? q + " " : std::string()) + median +
           " over " + std::to_string(people) + (people == 1 ? " participant" : " participants");
  }
  return out.empty() ? "" : "consistency over repeated blocks: " + out;
}

}  // namespace facestudy::study
