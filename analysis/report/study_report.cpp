#include "analysis/report/study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/report/exclusion_report.h"
#include "analysis/report/figure6.h"
#include "analysis/report/json_number.h"
#include "analysis/report/line_plot.h"
#include "analysis/report/pair_report.h"
#include "analysis/report/question_report.h"
#include "analysis/report/ranking_report.h"
#include "analysis/report/report_document.h"
#include "analysis/report/tail_words.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/number_text.h"
#include "facestudy/common/version.h"
#include "facestudy/formats/study_tables.h"

namespace facestudy::report {

namespace {
using nlohmann::json;
namespace fs = std::filesystem;

// A p value for a table cell: "< .001" or "0.012".
std::string P(double p) {
  return p < 0.001 ? "< .001" : ReportNumber("%.3f", p);
}
// A p value in a sentence: "p < .001" or "p = 0.012".
std::string PIs(double p) {
  if (std::isnan(p)) return "p undefined";
  return p < 0.001 ? "p < .001" : "p = " + ReportNumber("%.3f", p);
}

std::string G(double v) {
  return formats::FormatNumber(v);
}

// One expression's t test, effect size and Bayes factors in results.json.
json ExpressionJson(const study::ExpressionResult& e, stats::Tail tail) {
  json j({{"expression", e.expression},
          {"n", e.n},
          {"mean", JsonNumber(e.mean)},
          {"sem", JsonNumber(e.sem)},
          {"t", JsonNumber(e.t)},
          {"df", JsonNumber(e.df)},
          {"p", JsonNumber(e.p)},
          {"p_holm", JsonNumber(e.p_holm)},
          {"cohen_d", JsonNumber(e.cohen_d)},
          {"cohen_d_ci", {JsonNumber(e.d_ci_low), JsonNumber(e.d_ci_high)}},
          {"bf10", JsonNumber(e.bf10)},
          {"bf_plus0", JsonNumber(e.bf_plus0)},
          {"significant", e.significant}});
  if (tail != stats::Tail::kTwo) j["p_one_tailed"] = JsonNumber(e.p);
  return j;
}

json ResultsJson(const study::StudyResults& r) {
  json j;
  j["generator"] = std::string("facestudy analyze ") + kVersion;
  j["participants"] = r.participants.size();
  j["overall_preference"] = JsonNumber(r.overall_mean);
  j["tails"] = TailedWord(r.tail);
  for (const auto& e : r.per_expression) j["expressions"].push_back(ExpressionJson(e, r.tail));
  const auto& a = r.rm_anova;
  j["rm_anova"] = {{"F", JsonNumber(a.F)},
                   {"df1", JsonNumber(a.df1)},
                   {"df2", JsonNumber(a.df2)},
                   {"p", JsonNumber(a.p)},
                   {"partial_eta_squared", JsonNumber(a.partial_eta_squared)},
                   {"mauchly_W", JsonNumber(a.mauchly_w)},
                   {"mauchly_chi2", JsonNumber(a.mauchly_chi2)},
                   {"mauchly_df", JsonNumber(a.mauchly_df)},
                   {"mauchly_p", JsonNumber(a.mauchly_p)},
                   {"mauchly_p_first_order", JsonNumber(a.mauchly_p_first_order)},
                   {"gg_epsilon", JsonNumber(a.gg_epsilon)},
                   {"hf_epsilon", JsonNumber(a.hf_epsilon)},
                   {"p_gg", JsonNumber(a.p_gg)},
                   {"p_hf", JsonNumber(a.p_hf)},
                   {"n", a.n},
                   {"excluded", r.rm_excluded}};
  j["correlations"] = json::array();
  for (const auto& c : r.correlations)
    j["correlations"].push_back(
        {{"x", c.x},
         {"y", c.y},
         {"n", c.n},
         {"r", JsonNumber(c.r)},
         {"p", c.r ? JsonNumber(c.p) : json(nullptr)},
         {"ci", c.r ? json{JsonNumber(c.ci_low), JsonNumber(c.ci_high)} : json(nullptr)},
         {"spearman_rho", JsonNumber(c.spearman)},
         {kUndefinedText, !c.r.has_value()}});
  j["block_trend"] = {{"F", JsonNumber(r.block_trend.F)},
                      {"df1", JsonNumber(r.block_trend.df1)},
                      {"df2", JsonNumber(r.block_trend.df2)},
                      {"p", JsonNumber(r.block_trend.p)},
                      {"estimate", JsonNumber(r.block_trend.estimate)}};
  for (const auto& s : r.side_bias)
    j["side_bias"].push_back({{"participant", s.participant},
                              {"left", s.left},
                              {"n", s.n},
                              {"p", JsonNumber(s.p)},
                              {"p_holm", JsonNumber(s.p_holm)}});
  if (r.glmm) {
    const auto& g = *r.glmm;
    json fx = json::array();
    for (Eigen::Index i = 0; i < g.beta.size(); ++i)
      fx.push_back({{"term", g.names[static_cast<size_t>(i)]},
                    {"estimate", JsonNumber(g.beta[i])},
                    {"se", JsonNumber(g.se[i])},
                    {"z", JsonNumber(g.z[i])},
                    {"p", JsonNumber(g.p[i])},
                    {"odds_ratio", JsonNumber(std::exp(g.beta[i]))}});
    j["mixed_model"] = {{"family", "binomial(logit)"},
                        {"method", "Laplace"},
                        {"fixed", fx},
                        {"sd_participant", JsonNumber(g.sd1)},
                        {"sd_expression", JsonNumber(g.sd2)},
                        {"log_likelihood", JsonNumber(g.log_likelihood)},
                        {"converged", g.converged}};
  }
  for (const auto& p : r.paper_table)
    j["paper_comparison"].push_back(
        {{"statistic", p.statistic}, {"paper", p.paper}, {"ours", p.ours}});
  if (r.ranking) j["conditions"] = RankingJson(*r.ranking);
  j["pairs"] = PairAnalysisJson(r.pairs);
  if (!r.questions.empty()) j["questions"] = QuestionsJson(r.questions);
  if (r.exclusion) j["exclusions"] = ExclusionJson(*r.exclusion, r.plan.exclusions);
  j["notes"] = r.notes;
  return j;
}

// The tables beside the report, as CSV.
void WriteTables(const study::StudyResults& r, const fs::path& dir, int* files) {
  auto write = [&](const std::string& name, const std::vector<std::vector<std::string>>& rows) {
    WriteFileAtomically(dir / name, FormatCsv(rows));
    ++*files;
  };
  formats::PreferenceScores scores{r.participants, r.expressions, {}};
  for (size_t p = 0; p < r.participants.size(); ++p) {
    scores.score.emplace_back();
    for (size_t e = 0; e < r.expressions.size(); ++e)
      scores.score.back().push_back(
          r.preference(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(e)));
  }
  formats::WritePreferenceScores(scores, dir / "preference_scores.csv"), ++*files;
  std::vector<std::vector<std::string>> ex{
      {"expression", "n", "mean", "sem", "t", "df",
       r.tail == stats::Tail::kTwo ? "p_two_tailed" : "p_one_tailed", "p_holm", "cohen_d",
       "d_ci_low", "d_ci_high", "head_speed_mm_s", "bf10", "bf_plus0"}};
  for (size_t e = 0; e < r.per_expression.size(); ++e) {
    const auto& x = r.per_expression[e];
    ex.push_back({x.expression, std::to_string(x.n), G(x.mean), G(x.sem), G(x.t), G(x.df), G(x.p),
                  G(x.p_holm), G(x.cohen_d), G(x.d_ci_low), G(x.d_ci_high), G(r.head_speed_mm_s[e]),
                  G(x.bf10), G(x.bf_plus0)});
  }
  write("expressions.csv", ex);
  std::vector<std::vector<std::string>> co{
      {"x", "y", "n", "r", "p", "ci_low", "ci_high", "spearman_rho"}};
  for (const auto& c : r.correlations)
    co.push_back({c.x, c.y, std::to_string(c.n), c.r ? G(*c.r) : kUndefinedText, c.r ? G(c.p) : "",
                  c.r ? G(c.ci_low) : "", c.r ? G(c.ci_high) : "",
                  c.spearman ? G(*c.spearman) : ""});
  write("correlations.csv", co);
  std::vector<std::vector<std::string>> bl{{"expression"}};
  for (int b : r.blocks) bl[0].push_back("block_" + std::to_string(b));
  for (size_t e = 0; e < r.expressions.size(); ++e) {
    bl.push_back({r.expressions[e]});
    for (Eigen::Index b = 0; b < r.block_means.cols(); ++b)
      bl.back().push_back(G(r.block_means(static_cast<Eigen::Index>(e), b)));
  }
  write("block_means.csv", bl);
  std::vector<std::vector<std::string>> sb{
      {"participant", "left_responses", "trials", "p_binomial", "p_holm"}};
  for (const auto& s : r.side_bias)
    sb.push_back({s.participant, std::to_string(s.left), std::to_string(s.n), G(s.p), G(s.p_holm)});
  write("side_bias.csv", sb);
  write("pairs.csv", PairCsvRows(r.pairs));
  for (const study::QuestionResult& q : r.questions)  // ids are letters and digits
    write("pairs_" + q.id + ".csv", PairCsvRows(q.pairs));
  if (r.exclusion) write("exclusions.csv", ExclusionCsvRows(*r.exclusion));
}

// Figure 5 (morph weights over time, A above B) as SVG and PNG; returns the SVG bytes.
std::string WriteFigure5(const study::WeightCourses& w, const fs::path& dir, int* files) {
  auto panel = [&](const std::vector<std::string>& labels,
                   const std::vector<std::vector<double>>& cols, const std::string& t) {
    Panel p{w.expression + ": technique " + t, "time (s)", "morph weight", {}};
    for (size_t k = 0; k < labels.size(); ++k) p.series.push_back({labels[k], w.time_s, cols[k]});
    return p;
  };
  const std::vector<Panel> panels{panel(w.labels_a, w.a, "A"), panel(w.labels_b, w.b, "B")};
  WriteLinePanels(panels, dir / "figure5.svg");
  WriteLinePanels(panels, dir / "figure5.png");
  *files += 2;
  std::ifstream in(dir / "figure5.svg", std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// What the report calls a study's items: the paper's "expression", "item" in a lab's own
// study (an utterance, a sentence, a clip of its own).
std::string ItemWord(const study::StudyResults& r) {
  return r.plan.paper ? "expression" : "item";
}

void AnovaSection(const study::StudyResults& r, Document& doc) {
  const auto& a = r.rm_anova;
  const std::string item = ItemWord(r);
  doc.Heading("Repeated-measures ANOVA (" + item + ")");
  if (!(a.df1 >= 1 && a.df2 >= 1)) {  // one item, or too few complete participants
    doc.Paragraph("Not computed: it needs at least 2 " + item +
                  "s and 2 participants who saw every one of them.");
    return;
  }
  doc.Paragraph(
      "F(" + ReportNumber("%g", a.df1) + ", " + ReportNumber("%g", a.df2) +
      ") = " + ReportNumber("%.3f", a.F) + ", " + PIs(a.p) +
      ", partial η² = " + ReportNumber("%.3f", a.partial_eta_squared) +
      ". Mauchly's W = " + ReportNumber("%.3g", a.mauchly_w) + ", χ²(" +
      ReportNumber("%g", a.mauchly_df) + ") = " + ReportNumber("%.2f", a.mauchly_chi2) + ": " +
      PIs(a.mauchly_p) + " with the second-order term (R's mauchly.test), " +
      PIs(a.mauchly_p_first_order) + " first-order (SPSS, pingouin). Greenhouse-Geisser ε = " +
      ReportNumber("%.3f", a.gg_epsilon) + " (" + PIs(a.p_gg) +
      "), Huynh-Feldt ε = " + ReportNumber("%.3f", a.hf_epsilon) + " (" + PIs(a.p_hf) + ").");
}

void ModelSections(const study::StudyResults& r, Document& doc) {
  const std::string item = ItemWord(r);
  doc.Heading("Correlations");
  DocTable co{{"x", "y", "n", "r [95 % CI]", "p", "Spearman rho"}, {}, {}};
  for (const auto& c : r.correlations)
    co.rows.push_back({c.x, c.y, std::to_string(c.n),
                       c.r ? ReportNumber("%.3f", *c.r) + " [" + ReportNumber("%.2f", c.ci_low) +
                                 ", " + ReportNumber("%.2f", c.ci_high) + "]"
                           : std::string(kUndefinedText),
                       c.r ? P(c.p) : "",
                       c.spearman ? ReportNumber("%.3f", *c.spearman) : kUndefinedText});
  doc.Table(co);
  doc.Heading("Learning across blocks");
  if (!(r.block_trend.df2 >= 1))
    doc.Paragraph("Not computed: the trend over blocks needs at least 2 " + item +
                  "s (its repeated unit).");
  else
    doc.Paragraph("Linear trend of the mean preference over blocks, " + item +
                  "s as the repeated unit: F(1, " + ReportNumber("%g", r.block_trend.df2) + ") = " +
                  ReportNumber("%.3f", r.block_trend.F) + ", " + PIs(r.block_trend.p) + ".");
  int biased = 0;
  for (const auto& s : r.side_bias) biased += s.p_holm < 0.05;
  doc.Heading("Side bias");
  doc.Paragraph("Binomial test per participant of left against right key presses: " +
                std::to_string(biased) + " of " + std::to_string(r.side_bias.size()) +
                " participants biased after Holm correction (side_bias.csv).");
  if (r.glmm) {
    const auto& g = *r.glmm;
    doc.Heading("Mixed-effects logistic regression");
    doc.Paragraph(
        "`chose_a ~ 1 + (1 | participant) + (1 | " + item +
        ")`, Laplace approximation. Intercept " + ReportNumber("%.3f", g.beta[0]) + " (SE " +
        ReportNumber("%.3f", g.se[0]) + ", z = " + ReportNumber("%.2f", g.z[0]) + ", " +
        PIs(g.p[0]) + "), odds ratio for " + r.condition_a + " " +
        ReportNumber("%.2f", std::exp(g.beta[0])) + "; SD of participant intercepts " +
        ReportNumber("%.3f", g.sd1) + ", of " + item + " intercepts " +
        ReportNumber("%.3f", g.sd2) + (g.converged ? "" : " (optimiser did not converge)") + ".");
  }
}

// The report's content, once, for both renderings.
Document ReportDocument(const study::StudyResults& r, const std::string& fig6_svg,
                        const std::string& fig5_svg) {
  Document doc(r.plan.study_name.empty() ? "Study analysis" : r.plan.study_name);
  doc.Paragraph(std::to_string(r.participants.size()) + " participants, " +
                std::to_string(r.expressions.size()) + " " + ItemWord(r) + "s, " +
                std::to_string(r.blocks.size()) + " blocks. " +
                (r.plan.kind == "xab"
                     ? "Overall share choosing " + r.condition_a +
                           " as closer to the reference than " + r.condition_b
                     : "Overall preference for " + r.condition_a + " over " + r.condition_b) +
                ": " + ReportNumber("%.3f", r.overall_mean) + ".");
  // A study of several pairs answers its own question first; the paper's one pair keeps
  // the paper's sections first (WriteStudyReport adds the pair's section at the end).
  if (!r.questions.empty())
    AddQuestionReport(r, doc);
  else if (r.pairs.pairs.size() > 1)
    AddPairReport(r.pairs, doc);
  // Who was left out and why, before any statistic of those who stayed.
  if (r.exclusion) AddExclusionReport(*r.exclusion, r.plan.exclusions, doc);
  const bool speed = std::any_of(r.head_speed_mm_s.begin(), r.head_speed_mm_s.end(),
                                 [](double v) { return std::isfinite(v); });
  const std::string tailed = TailedWord(r.tail);
  doc.Figure({"figure6.png", fig6_svg,
              (r.plan.paper ? "Figure 6: mean" : "Mean") + std::string(" preference for ") +
                  r.condition_a + " over " + r.condition_b + " per " + ItemWord(r) +
                  " (±SEM); light bars p < .05 " + tailed +
                  (speed ? "; line: head speed (mm/s, right axis)" : "")});
  if (!fig5_svg.empty())
    doc.Figure({"figure5.png", fig5_svg,
                "Figure 5: morph weights over time, technique A (top) and B (bottom)"});
  doc.Heading("Preference per " + ItemWord(r));
  doc.Paragraph(
      std::string(r.tail == stats::Tail::kTwo ? "Two" : "One") +
      "-tailed t tests of the preference for " + r.condition_a + " over " + r.condition_b +
      " against 0.5 (df = n - 1), Holm-corrected p, Cohen's d with its 95 % CI; significant rows "
      "marked. " +
      (r.tail == stats::Tail::kTwo ? "BF10 is the JZS Bayes factor for a preference either way"
                                   : "BF+0 is the JZS Bayes factor for a preference in the "
                                     "declared direction") +
      " against chance (Cauchy prior, r = sqrt(2)/2, as R's ttestBF and JASP): above 3 "
      "is evidence for a preference, below 1/3 evidence for chance, between them neither.");
  const bool two = r.tail == stats::Tail::kTwo;
  DocTable ex{{ItemWord(r), "n", "mean", "SEM", "t", "p (" + tailed + ")", "p (Holm)",
               "d [95 % CI]", two ? "BF10" : "BF+0"},
              {},
              {}};
  for (const auto& x : r.per_expression) {
    ex.rows.push_back({x.expression, std::to_string(x.n), ReportNumber("%.3f", x.mean),
                       ReportNumber("%.3f", x.sem), ReportNumber("%.2f", x.t), P(x.p), P(x.p_holm),
                       ReportNumber("%.2f", x.cohen_d) + " [" + ReportNumber("%.2f", x.d_ci_low) +
                           ", " + ReportNumber("%.2f", x.d_ci_high) + "]",
                       ReportNumber("%.3g", two                            ? x.bf10
                                            : r.tail == stats::Tail::kLess ? x.bf_minus0
                                                                           : x.bf_plus0)});
    ex.highlight.push_back(x.significant);
  }
  doc.Table(ex);
  AnovaSection(r, doc);
  ModelSections(r, doc);
  if (!r.paper_table.empty()) {  // where the protocol declares the paper's analysis
    doc.Heading("The paper beside ours");
    DocTable pt{{"statistic", "Curio et al. 2006", "ours"}, {}, {}};
    for (const auto& p : r.paper_table) pt.rows.push_back({p.statistic, p.paper, p.ours});
    doc.Table(pt);
  }
  return doc;
}

}  // namespace

std::string Headline(const study::StudyResults& r) {
  std::string out = r.questions.empty() ? PairHeadlines(r.pairs) : QuestionHeadlines(r.questions);
  if (r.exclusion)
    out += std::to_string(r.exclusion->excluded.size()) + " of " +
           std::to_string(r.exclusion->participants_before) +
           " participants excluded by the protocol's rules (exclusions.csv)\n";
  return out;
}

std::string PaperTable(const study::StudyResults& r) {
  if (r.paper_table.empty()) return "";
  size_t w0 = 9, w1 = 5;
  for (const auto& p : r.paper_table)
    w0 = std::max(w0, p.statistic.size()), w1 = std::max(w1, p.paper.size());
  std::string o;
  char b[512];
  std::snprintf(b, sizeof b, "%-*s  %-*s  %s\n", int(w0), "statistic", int(w1), "paper", "ours");
  o += b;
  for (const auto& p : r.paper_table) {
    std::snprintf(b, sizeof b, "%-*s  %-*s  %s\n", int(w0), p.statistic.c_str(), int(w1),
                  p.paper.c_str(), p.ours.c_str());
    o += b;
  }
  return o;
}

ReportSummary WriteStudyReport(const study::StudyResults& r, const fs::path& dir,
                               const ModelCheck* check) {
  fs::create_directories(dir);
  ReportSummary sum;
  json results = ResultsJson(r);
  if (check) results["observer_check"] = ModelCheckJson(*check);
  WriteFileAtomically(dir / "results.json", results.dump(2) + "\n"), ++sum.files;
  WriteTables(r, dir, &sum.files);
  const std::string svg = Figure6(r, true);
  WriteFileAtomically(dir / "figure6.svg", svg), ++sum.files;
  WriteFileAtomically(dir / "figure6.png", Figure6(r, false)), ++sum.files;
  const std::string fig5 = r.figure5 ? WriteFigure5(*r.figure5, dir, &sum.files) : "";
  Document doc = ReportDocument(r, svg, fig5);
  if (r.ranking) AddRankingReport(*r.ranking, dir, doc, &sum.files);
  if (check) AddModelCheckReport(*check, dir, doc, &sum.files);
  if (r.pairs.pairs.size() == 1 && r.questions.empty()) AddPairReport(r.pairs, doc);
  if (!r.notes.empty()) {
    doc.Heading("Notes");
    doc.List(r.notes);
  }
  WriteFileAtomically(dir / "report.md", ToMarkdown(doc)), ++sum.files;
  WriteFileAtomically(dir / "report.html", ToHtml(doc)), ++sum.files;
  sum.paper_table = PaperTable(r);
  sum.headline = Headline(r);
  return sum;
}

}  // namespace facestudy::report
