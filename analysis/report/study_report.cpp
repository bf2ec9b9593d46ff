#include "analysis/report/study_report.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/report/line_plot.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/version.h"

namespace facestudy::report {

namespace {
using nlohmann::json;
namespace fs = std::filesystem;

json Num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}
json Num(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? json(*v) : json(nullptr);
}

std::string F(const char* f, double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "n/a" : (v > 0 ? "inf" : "-inf");
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string P(double p) {
  return p < 0.001 ? "< .001" : F("%.3f", p);
}

cairo_status_t Append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void Text(cairo_t* cr, double x, double y, const std::string& s, double size, double ax, double ay,
          double rotate = 0) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, rotate);
  cairo_move_to(cr, -ax * e.width - e.x_bearing, ay * e.height);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

// The paper's Figure 6: bars of mean preference for A with SEM, significant ones in a
// light colour, chance at 0.5, average head speed as a line on the right axis.
void DrawFigure6(cairo_t* cr, const study::StudyResults& r, double W, double H) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const double left = 70, right = 75, top = 40, bottom = 120;
  const double pw = W - left - right, ph = H - top - bottom;
  const int E = static_cast<int>(r.per_expression.size());
  double ymax = 1.0;
  auto Y = [&](double v) { return top + ph - v / ymax * ph; };
  double smax = 0;
  for (double s : r.head_speed_mm_s)
    if (std::isfinite(s)) smax = std::max(smax, s);
  const bool speed = smax > 0;
  smax = smax > 0 ? smax * 1.15 : 1;
  cairo_set_line_width(cr, 1);
  for (int i = 0; i <= 10; ++i) {
    const double v = i / 10.0;
    cairo_set_source_rgb(cr, 0.92, 0.92, 0.92);
    cairo_move_to(cr, left, Y(v)), cairo_line_to(cr, left + pw, Y(v)), cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    if (i % 2 == 0) Text(cr, left - 6, Y(v), F("%.1f", v), 11, 1, 0.5);
  }
  const double slot = pw / std::max(1, E), bw = slot * 0.62;
  for (int e = 0; e < E; ++e) {
    const auto& x = r.per_expression[e];
    const double cx = left + slot * (e + 0.5);
    if (x.significant)
      cairo_set_source_rgb(cr, 0.62, 0.79, 0.95);
    else
      cairo_set_source_rgb(cr, 0.16, 0.34, 0.58);
    if (std::isfinite(x.mean)) {
      cairo_rectangle(cr, cx - bw / 2, Y(x.mean), bw, Y(0) - Y(x.mean));
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_move_to(cr, cx, Y(x.mean - x.sem)), cairo_line_to(cr, cx, Y(x.mean + x.sem));
      cairo_move_to(cr, cx - 5, Y(x.mean + x.sem)), cairo_line_to(cr, cx + 5, Y(x.mean + x.sem));
      cairo_move_to(cr, cx - 5, Y(x.mean - x.sem)), cairo_line_to(cr, cx + 5, Y(x.mean - x.sem));
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    Text(cr, cx, Y(0) + 8, x.expression, 11, 1.0, 0.5, -M_PI / 3);
  }
  // Chance.
  cairo_set_source_rgb(cr, 0.5, 0.1, 0.1);
  const double dash[] = {5, 4};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_move_to(cr, left, Y(0.5)), cairo_line_to(cr, left + pw, Y(0.5)), cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  if (speed) {
    auto S = [&](double v) { return top + ph - v / smax * ph; };
    cairo_set_source_rgb(cr, 0.85, 0.45, 0.05);
    cairo_set_line_width(cr, 2);
    bool pen = false;
    for (int e = 0; e < E; ++e) {
      const double v = r.head_speed_mm_s[e];
      if (!std::isfinite(v)) {
        pen = false;
        continue;
      }
      const double cx = left + slot * (e + 0.5);
      if (pen)
        cairo_line_to(cr, cx, S(v));
      else
        cairo_move_to(cr, cx, S(v)), pen = true;
    }
    cairo_stroke(cr);
    for (int e = 0; e < E; ++e)
      if (std::isfinite(r.head_speed_mm_s[e])) {
        cairo_arc(cr, left + slot * (e + 0.5), S(r.head_speed_mm_s[e]), 3.5, 0, 2 * M_PI);
        cairo_fill(cr);
      }
    const double step = smax > 100 ? 50 : smax > 40 ? 20 : smax > 10 ? 5 : 1;
    for (double v = 0; v <= smax; v += step) Text(cr, left + pw + 6, S(v), F("%g", v), 11, 0, 0.5);
    Text(cr, W - 14, top + ph / 2, "head speed (mm/s)", 12, 0.5, 0.5, -M_PI / 2);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_stroke(cr);
  Text(cr, 18, top + ph / 2, "preference for technique A", 12, 0.5, 0.5, -M_PI / 2);
  Text(cr, left, 22,
       "Mean preference for A (+-SEM); light bars: p < .05 one-tailed; dashed: chance", 13, 0, 0);
}

std::string Figure6(const study::StudyResults& r, bool svg) {
  const int W = 900, H = 520;
  std::string bytes;
  cairo_surface_t* s = svg ? cairo_svg_surface_create_for_stream(Append, &bytes, W, H)
                           : cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
  cairo_t* cr = cairo_create(s);
  DrawFigure6(cr, r, W, H);
  cairo_destroy(cr);
  if (svg)
    cairo_surface_finish(s);
  else
    cairo_surface_write_to_png_stream(s, Append, &bytes);
  cairo_surface_destroy(s);
  return bytes;
}

std::string Base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v =
        (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
    out += t[v >> 18], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += t[v & 63];
  }
  if (i < in.size()) {
    unsigned v = (unsigned char)in[i] << 16;
    if (i + 1 < in.size()) v |= (unsigned char)in[i + 1] << 8;
    out += t[v >> 18], out += t[(v >> 12) & 63];
    out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string Csv(const std::vector<std::vector<std::string>>& rows) {
  std::string o;
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) {
      const bool q = r[i].find_first_of(",\"\n") != std::string::npos;
      std::string f = r[i];
      if (q) {
        std::string e = "\"";
        for (char c : f) e += c == '"' ? std::string("\"\"") : std::string(1, c);
        f = e + "\"";
      }
      o += (i ? "," : "") + f;
    }
    o += "\n";
  }
  return o;
}

std::string G(double v) {
  return std::isfinite(v) ? F("%.6g", v) : "";
}

json ResultsJson(const study::StudyResults& r) {
  json j;
  j["generator"] = std::string("facestudy analyze ") + kVersion;
  j["participants"] = r.participants.size();
  j["overall_preference"] = Num(r.overall_mean);
  for (const auto& e : r.per_expression)
    j["expressions"].push_back({{"expression", e.expression},
                                {"n", e.n},
                                {"mean", Num(e.mean)},
                                {"sem", Num(e.sem)},
                                {"t", Num(e.t)},
                                {"df", Num(e.df)},
                                {"p", Num(e.p)},
                                {"p_one_tailed", Num(e.p)},
                                {"p_holm", Num(e.p_holm)},
                                {"cohen_d", Num(e.cohen_d)},
                                {"cohen_d_ci", {Num(e.d_ci_low), Num(e.d_ci_high)}},
                                {"significant", e.significant}});
  const auto& a = r.rm_anova;
  j["rm_anova"] = {{"F", Num(a.F)},
                   {"df1", Num(a.df1)},
                   {"df2", Num(a.df2)},
                   {"p", Num(a.p)},
                   {"partial_eta_squared", Num(a.partial_eta_squared)},
                   {"mauchly_W", Num(a.mauchly_w)},
                   {"mauchly_chi2", Num(a.mauchly_chi2)},
                   {"mauchly_df", Num(a.mauchly_df)},
                   {"mauchly_p", Num(a.mauchly_p)},
                   {"gg_epsilon", Num(a.gg_epsilon)},
                   {"hf_epsilon", Num(a.hf_epsilon)},
                   {"p_gg", Num(a.p_gg)},
                   {"p_hf", Num(a.p_hf)},
                   {"n", a.n},
                   {"excluded", r.rm_excluded}};
  j["correlations"] = json::array();
  for (const auto& c : r.correlations)
    j["correlations"].push_back({{"x", c.x},
                                 {"y", c.y},
                                 {"n", c.n},
                                 {"r", Num(c.r)},
                                 {"p", c.r ? Num(c.p) : json(nullptr)},
                                 {"ci", c.r ? json{Num(c.ci_low), Num(c.ci_high)} : json(nullptr)},
                                 {"spearman_rho", Num(c.spearman)},
                                 {"undefined", !c.r.has_value()}});
  j["block_trend"] = {{"F", Num(r.block_trend.F)},
                      {"df1", Num(r.block_trend.df1)},
                      {"df2", Num(r.block_trend.df2)},
                      {"p", Num(r.block_trend.p)},
                      {"estimate", Num(r.block_trend.estimate)}};
  for (const auto& s : r.side_bias)
    j["side_bias"].push_back({{"participant", s.participant},
                              {"left", s.left},
                              {"n", s.n},
                              {"p", Num(s.p)},
                              {"p_holm", Num(s.p_holm)}});
  if (r.glmm) {
    const auto& g = *r.glmm;
    json fx = json::array();
    for (Eigen::Index i = 0; i < g.beta.size(); ++i)
      fx.push_back({{"term", g.names[static_cast<size_t>(i)]},
                    {"estimate", Num(g.beta[i])},
                    {"se", Num(g.se[i])},
                    {"z", Num(g.z[i])},
                    {"p", Num(g.p[i])},
                    {"odds_ratio", Num(std::exp(g.beta[i]))}});
    j["mixed_model"] = {{"family", "binomial(logit)"},
                        {"method", "Laplace"},
                        {"fixed", fx},
                        {"sd_participant", Num(g.sd1)},
                        {"sd_expression", Num(g.sd2)},
                        {"log_likelihood", Num(g.log_likelihood)},
                        {"converged", g.converged}};
  }
  for (const auto& p : r.paper_table)
    j["paper_comparison"].push_back(
        {{"statistic", p.statistic}, {"paper", p.paper}, {"ours", p.ours}});
  j["notes"] = r.notes;
  return j;
}

}  // namespace

std::string PaperTable(const study::StudyResults& r) {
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

ReportSummary WriteStudyReport(const study::StudyResults& r, const fs::path& dir) {
  fs::create_directories(dir);
  ReportSummary sum;
  auto write = [&](const std::string& name, const std::string& bytes) {
    WriteFileAtomically(dir / name, bytes);
    ++sum.files;
  };
  write("results.json", ResultsJson(r).dump(2) + "\n");

  // Tables.
  std::vector<std::vector<std::string>> scores{{"participant"}};
  for (const auto& e : r.expressions) scores[0].push_back(e);
  for (size_t p = 0; p < r.participants.size(); ++p) {
    scores.push_back({r.participants[p]});
    for (size_t e = 0; e < r.expressions.size(); ++e)
      scores.back().push_back(G(r.preference(p, e)));
  }
  write("preference_scores.csv", Csv(scores));
  std::vector<std::vector<std::string>> ex{{"expression", "n", "mean", "sem", "t", "df",
                                            "p_one_tailed", "p_holm", "cohen_d", "d_ci_low",
                                            "d_ci_high", "head_speed_mm_s"}};
  for (size_t e = 0; e < r.per_expression.size(); ++e) {
    const auto& x = r.per_expression[e];
    ex.push_back({x.expression, std::to_string(x.n), G(x.mean), G(x.sem), G(x.t), G(x.df), G(x.p),
                  G(x.p_holm), G(x.cohen_d), G(x.d_ci_low), G(x.d_ci_high),
                  G(r.head_speed_mm_s[e])});
  }
  write("expressions.csv", Csv(ex));
  std::vector<std::vector<std::string>> co{
      {"x", "y", "n", "r", "p", "ci_low", "ci_high", "spearman_rho"}};
  for (const auto& c : r.correlations)
    co.push_back({c.x, c.y, std::to_string(c.n), c.r ? G(*c.r) : "undefined", c.r ? G(c.p) : "",
                  c.r ? G(c.ci_low) : "", c.r ? G(c.ci_high) : "",
                  c.spearman ? G(*c.spearman) : ""});
  write("correlations.csv", Csv(co));
  std::vector<std::vector<std::string>> bl{{"expression"}};
  for (int b : r.blocks) bl[0].push_back("block_" + std::to_string(b));
  for (size_t e = 0; e < r.expressions.size(); ++e) {
    bl.push_back({r.expressions[e]});
    for (Eigen::Index b = 0; b < r.block_means.cols(); ++b)
      bl.back().push_back(G(r.block_means(e, b)));
  }
  write("block_means.csv", Csv(bl));
  std::vector<std::vector<std::string>> sb{
      {"participant", "left_responses", "trials", "p_binomial", "p_holm"}};
  for (const auto& s : r.side_bias)
    sb.push_back({s.participant, std::to_string(s.left), std::to_string(s.n), G(s.p), G(s.p_holm)});
  write("side_bias.csv", Csv(sb));
  const std::string svg = Figure6(r, true), png = Figure6(r, false);
  write("figure6.svg", svg);
  write("figure6.png", png);
  std::string figure5_svg;
  if (r.figure5) {
    // The paper's Figure 5: morph weights over time, technique A above technique B.
    const auto& w = *r.figure5;
    auto panel = [&](const std::vector<std::string>& labels,
                     const std::vector<std::vector<double>>& cols, const std::string& t) {
      Panel p{w.expression + ": technique " + t, "time (s)", "morph weight", {}};
      for (size_t k = 0; k < labels.size(); ++k) p.series.push_back({labels[k], w.time_s, cols[k]});
      return p;
    };
    const std::vector<Panel> panels{panel(w.labels_a, w.a, "A"), panel(w.labels_b, w.b, "B")};
    WriteLinePanels(panels, dir / "figure5.svg");
    WriteLinePanels(panels, dir / "figure5.png");
    sum.files += 2;
    std::ifstream in(dir / "figure5.svg");
    figure5_svg.assign(std::istreambuf_iterator<char>(in), {});
  }

  // Markdown and HTML share the same sections.
  std::ostringstream md, html;
  const auto& a = r.rm_anova;
  md << "# Study analysis\n\n"
     << r.participants.size() << " participants, " << r.expressions.size() << " expressions, "
     << r.blocks.size()
     << " blocks. Overall preference for technique A: " << F("%.3f", r.overall_mean) << ".\n\n";
  md << "![Figure 6](figure6.png)\n\n";
  if (r.figure5) md << "![Figure 5](figure5.png)\n\n";
  md << "## Preference per expression\n\nOne-tailed t tests against "
        "0.5 (df = n - 1), "
        "Holm-corrected p, Cohen's d with its 95 % CI.\n\n| expression | n | mean | SEM | t | p | "
        "p (Holm) | d [95 % CI] |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const auto& x : r.per_expression)
    md << "| " << x.expression << (x.significant ? " *" : "") << " | " << x.n << " | "
       << F("%.3f", x.mean) << " | " << F("%.3f", x.sem) << " | " << F("%.2f", x.t) << " | "
       << P(x.p) << " | " << P(x.p_holm) << " | " << F("%.2f", x.cohen_d) << " ["
       << F("%.2f", x.d_ci_low) << ", " << F("%.2f", x.d_ci_high) << "] |\n";
  md << "\n## Repeated-measures ANOVA (expression)\n\nF(" << F("%g", a.df1) << ", "
     << F("%g", a.df2) << ") = " << F("%.3f", a.F) << ", p = " << P(a.p)
     << ", partial eta^2 = " << F("%.3f", a.partial_eta_squared)
     << ". Mauchly's W = " << F("%.3g", a.mauchly_w) << " (chi^2(" << F("%g", a.mauchly_df)
     << ") = " << F("%.2f", a.mauchly_chi2) << ", p = " << P(a.mauchly_p)
     << "); Greenhouse-Geisser epsilon = " << F("%.3f", a.gg_epsilon) << " (p = " << P(a.p_gg)
     << "), Huynh-Feldt epsilon = " << F("%.3f", a.hf_epsilon) << " (p = " << P(a.p_hf) << ").\n";
  md << "\n## Correlations\n\n| x | y | n | r [95 % CI] | p | Spearman rho "
        "|\n|---|---|---|---|---|---|\n";
  for (const auto& c : r.correlations)
    md << "| " << c.x << " | " << c.y << " | " << c.n << " | "
       << (c.r ? F("%.3f", *c.r) + " [" + F("%.2f", c.ci_low) + ", " + F("%.2f", c.ci_high) + "]"
               : std::string("undefined"))
       << " | " << (c.r ? P(c.p) : "") << " | "
       << (c.spearman ? F("%.3f", *c.spearman) : "undefined") << " |\n";
  md << "\n## Learning across blocks\n\nLinear trend of the mean preference over blocks, "
        "expressions as the repeated "
        "unit: F(1, "
     << F("%g", r.block_trend.df2) << ") = " << F("%.3f", r.block_trend.F)
     << ", p = " << P(r.block_trend.p) << ".\n";
  int biased = 0;
  for (const auto& s : r.side_bias) biased += s.p_holm < 0.05;
  md << "\n## Side bias\n\nBinomial test per participant of left against right key presses: "
     << biased << " of " << r.side_bias.size()
     << " participants biased after Holm correction (side_bias.csv).\n";
  if (r.glmm) {
    const auto& g = *r.glmm;
    md << "\n## Mixed-effects logistic regression\n\nchose_a ~ 1 + (1 | participant) + (1 | "
          "expression), Laplace "
          "approximation. Intercept "
       << F("%.3f", g.beta[0]) << " (SE " << F("%.3f", g.se[0]) << ", z = " << F("%.2f", g.z[0])
       << ", p = " << P(g.p[0]) << "), odds ratio for A " << F("%.2f", std::exp(g.beta[0]))
       << "; SD of participant intercepts " << F("%.3f", g.sd1) << ", of expression intercepts "
       << F("%.3f", g.sd2) << (g.converged ? "" : " (optimiser did not converge)") << ".\n";
  }
  md << "\n## The paper beside ours\n\n| statistic | Curio et al. 2006 | ours |\n|---|---|---|\n";
  for (const auto& p : r.paper_table)
    md << "| " << p.statistic << " | " << p.paper << " | " << p.ours << " |\n";
  if (!r.notes.empty()) {
    md << "\n## Notes\n\n";
    for (const auto& n : r.notes) md << "- " << n << "\n";
  }
  write("report.md", md.str());

  // HTML: the Markdown's content with the SVG figure inline and the PNG as a fallback.
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>facestudy: "
          "study analysis</title>\n"
          "<style>body{font-family:DejaVu Sans,sans-serif;max-width:980px;margin:2em "
          "auto;color:#222}"
          "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px "
          "8px;text-align:left}"
          "th{background:#f3f3f3}.sig{background:#e4f0fb}.note{color:#7a4a00}</style></"
          "head><body>\n";
  html << "<h1>Study analysis</h1>\n<p>" << r.participants.size() << " participants, "
       << r.expressions.size() << " expressions, " << r.blocks.size()
       << " blocks. Overall preference for technique A: " << F("%.3f", r.overall_mean) << ".</p>\n";
  const size_t svg_start = svg.find("<svg");
  html << "<figure>" << (svg_start == std::string::npos ? "" : svg.substr(svg_start))
       << "<figcaption>Figure 6: mean preference for A (&plusmn;SEM); light bars p &lt; .05 "
          "one-tailed; line: head "
          "speed.</figcaption></figure>\n";
  if (!figure5_svg.empty()) {
    const size_t at = figure5_svg.find("<svg");
    html << "<figure>" << figure5_svg.substr(at == std::string::npos ? 0 : at)
         << "<figcaption>Figure 5: morph weights over time, technique A (top) and B "
            "(bottom).</figcaption></figure>\n";
  }
  html << "<h2>Preference per "
          "expression</h2><table><tr><th>expression</th><th>n</th><th>mean</th><th>SEM</th><th>t</"
          "th>"
          "<th>p (one-tailed)</th><th>p (Holm)</th><th>Cohen's d [95% CI]</th></tr>\n";
  for (const auto& x : r.per_expression)
    html << "<tr" << (x.significant ? " class=\"sig\"" : "") << "><td>" << x.expression
         << "</td><td>" << x.n << "</td><td>" << F("%.3f", x.mean) << "</td><td>"
         << F("%.3f", x.sem) << "</td><td>" << F("%.2f", x.t) << "</td><td>" << P(x.p)
         << "</td><td>" << P(x.p_holm) << "</td><td>" << F("%.2f", x.cohen_d) << " ["
         << F("%.2f", x.d_ci_low) << ", " << F("%.2f", x.d_ci_high) << "]</td></tr>\n";
  html << "</table>\n<h2>Repeated-measures ANOVA</h2><p>F(" << F("%g", a.df1) << ", "
       << F("%g", a.df2) << ") = " << F("%.3f", a.F) << ", p = " << P(a.p)
       << "; Mauchly's W = " << F("%.3g", a.mauchly_w) << ", p = " << P(a.mauchly_p)
       << "; GG &epsilon; = " << F("%.3f", a.gg_epsilon) << " (p = " << P(a.p_gg)
       << "), HF &epsilon; = " << F("%.3f", a.hf_epsilon) << " (p = " << P(a.p_hf) << ").</p>\n";
  html << "<h2>Correlations</h2><table><tr><th>x</th><th>y</th><th>n</th><th>r [95% "
          "CI]</th><th>p</th><th>Spearman</th></tr>\n";
  for (const auto& c : r.correlations)
    html << "<tr><td>" << c.x << "</td><td>" << c.y << "</td><td>" << c.n << "</td><td>"
         << (c.r ? F("%.3f", *c.r) + " [" + F("%.2f", c.ci_low) + ", " + F("%.2f", c.ci_high) + "]"
                 : std::string("undefined"))
         << "</td><td>" << (c.r ? P(c.p) : "") << "</td><td>"
         << (c.spearman ? F("%.3f", *c.spearman) : "undefined") << "</td></tr>\n";
  html << "</table>\n<h2>Learning across blocks</h2><p>Linear trend, expressions as the repeated "
          "unit: F(1, "
       << F("%g", r.block_trend.df2) << ") = " << F("%.3f", r.block_trend.F)
       << ", p = " << P(r.block_trend.p) << ".</p>\n";
  html << "<h2>Side bias</h2><p>" << biased << " of " << r.side_bias.size()
       << " participants pressed one side more often than chance (binomial test, Holm).</p>\n";
  if (r.glmm) {
    const auto& g = *r.glmm;
    html << "<h2>Mixed-effects logistic regression</h2><p>chose_a ~ 1 + (1|participant) + "
            "(1|expression), Laplace: "
            "intercept "
         << F("%.3f", g.beta[0]) << " (SE " << F("%.3f", g.se[0]) << ", p = " << P(g.p[0])
         << "), odds ratio " << F("%.2f", std::exp(g.beta[0])) << "; SD participant "
         << F("%.3f", g.sd1) << ", SD expression " << F("%.3f", g.sd2) << ".</p>\n";
  }
  html << "<h2>The paper beside ours</h2><table><tr><th>statistic</th><th>Curio et al. "
          "2006</th><th>ours</th></tr>\n";
  for (const auto& p : r.paper_table)
    html << "<tr><td>" << p.statistic << "</td><td>" << p.paper << "</td><td>" << p.ours
         << "</td></tr>\n";
  html << "</table>\n";
  if (!r.notes.empty()) {
    html << "<h2>Notes</h2><ul>";
    for (const auto& n : r.notes) html << "<li class=\"note\">" << n << "</li>";
    html << "</ul>\n";
  }
  html << "<p><img alt=\"Figure 6 (PNG)\" style=\"display:none\" src=\"data:image/png;base64,"
       << Base64(png) << "\"></p>\n</body></html>\n";
  write("report.html", html.str());
  sum.paper_table = PaperTable(r);
  return sum;
}

}  // namespace facestudy::report
