#include "analysis/report/ratings_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "analysis/report/mushra_figure.h"
#include "analysis/report/report_document.h"
#include "facestudy/common/atomic_output.h"

namespace facestudy::report {

namespace fs = std::filesystem;

namespace {

std::string Num(double v, const char* format = "%.2f") {
  if (!std::isfinite(v)) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

std::string Interval(double lo, double hi) {
  return std::isfinite(lo) ? Num(lo) + " to " + Num(hi) : "n/a (one participant)";
}

std::string P(double p) {
  return !std::isfinite(p) ? "n/a" : p < 0.001 ? "< 0.001" : Num(p, "%.3f");
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Scores of `question` (conditions only) as a table.
DocTable ScoreTable(const std::vector<study::Mos>& scores, const std::string& question,
                    const char* what) {
  DocTable t{{"Condition", "Participants", what, "95 % interval"}, {}, {}};
  for (const study::Mos& m : scores)
    if (m.question == question && m.item.empty())
      t.rows.push_back({m.condition, std::to_string(m.participants), Num(m.mean),
                        Interval(m.ci_low, m.ci_high)});
  return t;
}

// The model's effects of each condition against the first (its reference).
void ModelSection(Document& doc, const study::RatingsModel& m) {
  if (!m.fitted) {
    doc.Paragraph("The mixed model was not fitted: " + m.not_fitted + ".");
    return;
  }
  const std::string base = m.conditions.empty() ? std::string() : m.conditions.front();
  DocTable t{{"Condition", "Effect against " + base, "Standard error", "p"}, {}, {}};
  for (size_t k = 1; k < m.conditions.size(); ++k) {
    const Eigen::Index i = static_cast<Eigen::Index>(k - 1);
    if (m.linear)
      t.rows.push_back(
          {m.conditions[k], Num(m.lmm.beta[i + 1], "%.3f"), Num(m.lmm.se[i + 1], "%.3f"), "n/a"});
    else
      t.rows.push_back(
          {m.conditions[k], Num(m.fit.beta[i], "%.3f"), Num(m.fit.se[i], "%.3f"), P(m.fit.p[i])});
    t.highlight.push_back(!m.linear && m.fit.p[i] < 0.05);
  }
  doc.Paragraph(m.linear ? "A linear mixed model (REML) of the ratings: each condition's effect "
                           "in the rating's unit, with random intercepts for participants and "
                           "items."
                         : "A cumulative link mixed model (logit) of the ratings: each "
                           "condition's effect in log odds of a higher point, with random "
                           "intercepts for participants and items.");
  doc.Table(t);
}

void ScreeningSection(Document& doc, const RatingsReportInput& in) {
  doc.Heading("Observer screening");
  DocTable t{{"Rule", "Question", "Participant", "Presentations", "Outside above", "Outside below"},
             {},
             {}};
  std::set<std::string> rules;
  for (const study::ObserverScreening& s : in.screening) {
    const bool mushra = s.rule == "MUSHRA";
    const std::string share = Num(100 * s.bound, "%g") + " %";
    rules.insert(mushra ? "BS.1534's post-screening (the hidden reference below 90 in more than " +
                              share + " of the items)"
                        : "ITU-R BT.500's screening (scores outside its limit in more than " +
                              share + " of the presentations)");
    if (s.rejected)
      t.rows.push_back({mushra ? "BS.1534 (hidden reference)" : "BT.500", s.question, s.participant,
                        std::to_string(s.presentations), std::to_string(s.above),
                        std::to_string(s.below)});
  }
  std::string which;
  for (const std::string& r : rules) which += (which.empty() ? "" : " and ") + r;
  if (t.rows.empty()) {
    doc.Paragraph("No observer was rejected by " + which + ".");
    return;
  }
  doc.Paragraph(std::to_string(t.rows.size()) + " observer rejection(s) by " + which + "; " +
                (in.screened_out
                     ? "their ratings are left out of everything above."
                     : "their ratings are kept (the analysis was asked to keep them)."));
  doc.Table(t);
}

void SubjectSection(Document& doc, const RatingsReportInput& in) {
  doc.Heading("Observers' bias and inconsistency (ITU-T P.913)");
  for (const study::SubjectModelResult& r : in.subjects) {
    if (!r.fitted) {
      doc.Paragraph(r.question + ": not fitted, " + r.not_fitted + ".");
      continue;
    }
    DocTable t{{"Participant", "Bias", "95 % interval", "Inconsistency", "95 % interval"}, {}, {}};
    for (size_t i = 0; i < r.participants.size(); ++i) {
      const auto& b = r.fit.bias[i];
      const auto& v = r.fit.inconsistency[i];
      t.rows.push_back({r.participants[i], Num(b.value), Interval(b.ci_low, b.ci_high),
                        Num(v.value), Interval(v.ci_low, v.ci_high)});
    }
    doc.Paragraph(r.question +
                  ": each observer's bias (added to every rating) and inconsistency "
                  "(the sd of the ratings about quality plus bias), in the rating's "
                  "unit, by maximum likelihood.");
    doc.Table(t);
  }
}

}  // namespace

void WriteRatingsReport(const RatingsReportInput& in, const fs::path& dir) {
  const study::RatingsTable& t = *in.table;
  std::set<std::string> participants, items;
  for (const study::Rating& r : t.ratings) participants.insert(r.participant), items.insert(r.item);
  Document doc("Ratings");
  doc.Paragraph(std::to_string(t.ratings.size()) + " ratings by " +
                std::to_string(participants.size()) + " participants of " +
                std::to_string(items.size()) + " items in " + std::to_string(t.conditions.size()) +
                " conditions. Mean opinion scores with 95 % intervals (Student t over "
                "participants, each participant's mean first).");
  doc.Figure({"mos.png", ReadText(dir / "mos.svg"),
              "Mean opinion score of each condition, with its 95 % interval."});
  double lo = 1e300, hi = -1e300;
  for (const study::Rating& r : t.ratings) lo = std::min(lo, r.value), hi = std::max(hi, r.value);
  const bool boxes = !in.differences.empty() && lo >= 0 && hi <= 100;  // BS.1534's 0-100 scale
  if (boxes) {
    WriteMushraFigure(t, dir / "mushra");
    doc.Figure({"mushra.png", ReadText(dir / "mushra.svg"),
                "The ratings of each condition as BS.1534 draws them: median, quartiles, "
                "whiskers to 1.5 box lengths, the ratings beyond as dots."});
  }
  for (size_t q = 0; q < t.questions.size(); ++q) {
    doc.Heading(t.questions[q]);
    doc.Table(ScoreTable(in.mos, t.questions[q], "Mean opinion score"));
    if (boxes) {
      doc.Paragraph("Each condition's difference to the reference, " + in.reference +
                    " (per participant the mean over items of the condition's rating less the "
                    "reference's of the same item):");
      doc.Table(ScoreTable(in.differences, t.questions[q], "Difference"));
    }
    if (q < in.models.size()) ModelSection(doc, in.models[q]);
  }
  ScreeningSection(doc, in);
  SubjectSection(doc, in);
  WriteFileAtomically(dir / "report.html", ToHtml(doc));
  WriteFileAtomically(dir / "report.md", ToMarkdown(doc));
}

}  // namespace facestudy::report
