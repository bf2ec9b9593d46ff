#include "analysis/report/pair_report.h"

#include <algorithm>

#include "analysis/report/json_number.h"
#include "facestudy/common/number_text.h"
#include "facestudy/formats/study_tables.h"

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
               {"p_adjusted", JsonNumber(c.p_adjusted)},
               {"cohen_d", JsonNumber(t.cohen_d)},
               {"cohen_d_ci", {JsonNumber(t.d_ci_low), JsonNumber(t.d_ci_high)}},
               {"bf10", JsonNumber(c.bayes.bf10)},
               {"bf_plus0", JsonNumber(c.bayes.bf_plus0)},
               {"bf_minus0", JsonNumber(c.bayes.bf_minus0)}});
}
// The tail in words, for a column header and the section's paragraph.
const char* TailWords(stats::Tail tail) {
  switch (tail) {
    case stats::Tail::kGreater:
      return "one-tailed, toward the first condition";
    case stats::Tail::kLess:
      return "one-tailed, toward the second condition";
    case stats::Tail::kTwo:
      break;
  }
  return "two-tailed";
}

// The Bayes factor beside the declared tail, and its name.
const char* BayesName(stats::Tail tail) {
  return tail == stats::Tail::kGreater ? "BF+0" : tail == stats::Tail::kLess ? "BF-0" : "BF10";
}
double BayesOf(const study::PairCell& c, stats::Tail tail) {
  return tail == stats::Tail::kGreater ? c.bayes.bf_plus0
         : tail == stats::Tail::kLess  ? c.bayes.bf_minus0
                                       : c.bayes.bf10;
}

// A p value for a table cell: "< .001" or "0.012".
std::string PCell(double p) {
  return p < 0.001 ? "< .001" : ReportNumber("%.3f", p);
}

std::string Percent(double fraction) {
  return ReportNumber("%.0f", 100 * fraction);
}

// The first condition's share of the cell's trials with its interval: "78 % [71, 84]".
std::string Share(const study::PairCell& c) {
  if (c.trials == 0) return "no trials";
  return Percent(c.proportion) + " % [" + Percent(c.interval.low) + ", " +
         Percent(c.interval.high) + "]";
}

std::string PairName(const study::PairResult& r) {
  return r.first + " vs " + r.second;
}

// The share per item: items as rows, pairs as columns; "-" where a pair has no trials.
DocTable ItemTable(const study::PairAnalysis& a) {
  DocTable t{{"item"}, {}, {}};
  for (const study::PairResult& r : a.pairs) t.header.push_back(PairName(r));
  for (const std::string& item : a.items) {
    std::vector<std::string> row{item};
    bool any = false;
    for (const study::PairResult& r : a.pairs) {
      const auto c = std::find_if(r.items.begin(), r.items.end(),
                                  [&](const study::PairCell& x) { return x.item == item; });
      any |= c != r.items.end();
      row.push_back(c != r.items.end() ? Share(*c) : "-");
    }
    if (any) t.rows.push_back(std::move(row));
  }
  return t;
}

std::vector<std::string> CsvRow(const study::PairResult& r, const study::PairCell& c) {
  const auto G = [](double v) { return formats::FormatNumber(v); };
  const stats::OneSampleT& t = c.test;
  return {r.first,
          r.second,
          c.item.empty() ? "all" : c.item,
          std::to_string(c.trials),
          std::to_string(c.wins),
          G(c.proportion),
          G(c.interval.low),
          G(c.interval.high),
          G(t.t),
          G(t.df),
          G(t.p),
          G(c.p_adjusted),
          G(t.cohen_d),
          G(c.bayes.bf10),
          G(c.bayes.bf_plus0),
          G(c.bayes.bf_minus0)};
}

// The correction in words: "Holm", "Bonferroni", or empty for none.
std::string CorrectionName(const std::string& c) {
  return c == "holm" ? "Holm" : c == "bonferroni" ? "Bonferroni" : "";
}

}  // namespace

std::string PairCellSummary(const study::PairResult& r, const study::PairCell& c) {
  return Share(c) + ", " + BayesName(r.tail) + " = " + ReportNumber("%.3g", BayesOf(c, r.tail));
}

void AddPairReport(const study::PairAnalysis& a, Document& doc, const std::string& heading) {
  if (a.pairs.empty()) return;
  const std::string level = ReportNumber("%g", 100 * a.confidence) + " %";
  const std::string tail = a.toward.empty() ? std::string(TailWords(a.tail))
                                            : "one-tailed toward " + a.toward +
                                                  " in a pair that has it, else two-tailed";
  const std::string bf = a.toward.empty() ? BayesName(a.tail) : "BF";
  const std::string corrected = CorrectionName(a.correction);
  // What a trial's choice says: the more natural clip, or in XAB the closer candidate.
  const std::string chosen = a.xab ? "first condition was chosen as closer to the reference"
                                   : "first condition was chosen";
  doc.Heading(heading);
  doc.Paragraph(
      std::to_string(a.pairs.size()) + (a.pairs.size() == 1 ? " pair" : " pairs") +
      " of conditions, each over every item: its trials, the share of them in which the " + chosen +
      " with its exact " + level +
      " interval (Clopper-Pearson, as R's binom.test), each participant's share tested "
      "against 50 % (" +
      tail + " t test, df = participants - 1), Cohen's d with its " + level +
      " interval, the JZS Bayes factor " + bf +
      " (Cauchy prior, r = sqrt(2)/2, as R's ttestBF and JASP: above 3 is evidence for a "
      "preference, below 1/3 evidence for none" +
      (a.toward.empty() ? std::string()
                        : "; BF+0 toward " + a.toward + " where a pair has it, else BF10") +
      ")" +
      (corrected.empty()
           ? ", p uncorrected (the protocol declares no correction); marked rows have p "
             "below .05."
           : " and p corrected by " + corrected +
                 " over the pairs; marked rows have a corrected p below .05."));
  DocTable t{{"pair", "trials",
              (a.xab ? "first closer to the reference [" : "first chosen [") + level + " CI]", "t",
              "df", a.toward.empty() ? "p (" + tail + ")" : "p", "d [" + level + " CI]", bf},
             {},
             {}};
  if (!corrected.empty()) t.header.push_back("p (" + corrected + ")");
  for (const study::PairResult& r : a.pairs) {
    const study::PairCell& c = r.overall;
    t.rows.push_back(
        {PairName(r), std::to_string(c.trials), Share(c), ReportNumber("%.2f", c.test.t),
         ReportNumber("%g", c.test.df), PCell(c.test.p),
         ReportNumber("%.2f", c.test.cohen_d) + " [" + ReportNumber("%.2f", c.test.d_ci_low) +
             ", " + ReportNumber("%.2f", c.test.d_ci_high) + "]",
         ReportNumber("%.3g", BayesOf(c, r.tail))});
    if (!corrected.empty()) t.rows.back().push_back(PCell(c.p_adjusted));
    t.highlight.push_back(c.p_adjusted < 0.05);
  }
  doc.Table(t);
  const DocTable items = ItemTable(a);
  if (!items.rows.empty()) {
    doc.Paragraph("Per item, the share of each pair's trials in which its " + chosen +
                  ", with its exact " + level + " interval.");
    doc.Table(items);
  }
  if (!a.notes.empty()) doc.List(a.notes);
}

std::vector<std::vector<std::string>> PairCsvRows(const study::PairAnalysis& a) {
  std::vector<std::vector<std::string>> rows{{"pair_first", "pair_second", "item", "trials", "wins",
                                              "share", "ci_low", "ci_high", "t", "df", "p",
                                              "p_adjusted", "d", "bf10", "bf_plus0", "bf_minus0"}};
  for (const study::PairResult& r : a.pairs) {
    rows.push_back(CsvRow(r, r.overall));
    for (const study::PairCell& c : r.items) rows.push_back(CsvRow(r, c));
  }
  return rows;
}

json PairAnalysisJson(const study::PairAnalysis& a) {
  json pairs = json::array();
  for (const study::PairResult& r : a.pairs) {
    json items = json::array();
    for (const study::PairCell& c : r.items) items.push_back(CellJson(c));
    pairs.push_back({{"first", r.first},
                     {"second", r.second},
                     {"tail", TailName(r.tail)},
                     {"participants", r.participants.size()},
                     {"overall", CellJson(r.overall)},
                     {"items", items}});
  }
  return json({{"design", a.xab ? "xab" : "pairs"},
               {"tail", TailName(a.tail)},
               {"toward", a.toward},
               {"correction", a.correction},
               {"confidence", a.confidence},
               {"items", a.items},
               {"notes", a.notes},
               {"pairs", pairs}});
}

std::string PairHeadlines(const study::PairAnalysis& a) {
  const std::string corrected = CorrectionName(a.correction);
  std::string out;
  for (const study::PairResult& r : a.pairs) {
    const study::PairCell& c = r.overall;
    out += PairName(r) + ": " + Share(c) + ", " + BayesName(r.tail) + " = " +
           ReportNumber("%.3g", BayesOf(c, r.tail)) + ", p" +
           (corrected.empty() ? "" : " (" + corrected + ")") + " = " +
           ReportNumber("%.3g", corrected.empty() ? c.test.p : c.p_adjusted) + "\n";
  }
  return out;
}

}  // namespace facestudy::report
