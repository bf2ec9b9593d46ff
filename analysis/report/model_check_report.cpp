#include "analysis/report/model_check_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/report/cairo_canvas.h"
#include "analysis/report/json_number.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/number_text.h"

namespace facestudy::report {

namespace fs = std::filesystem;

namespace {

// A value for people: ReportNumber's one spelling of NaN ("undefined") and infinity ("inf").
std::string Value(double v) {
  return ReportNumber("%.3g", v);
}

int Inside(const ModelCheck& c) {
  int n = 0;
  for (const ModelCheckRow& r : c.rows) n += r.inside;
  return n;
}

// One row per statistic on its own axis (the range's span, the paper's and our values
// included): the 95 % range as a bar, the median a tick, the paper a red diamond, this
// study a black dot.
std::string ModelCheckFigure(const ModelCheck& c, bool svg) {
  const int W = 760, row = 44, top = 56, H = top + row * static_cast<int>(c.rows.size()) + 40;
  return RenderCairo(svg, W, H, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    CairoText(cr, 20, 18, "Simulated studies (95 % range, median) beside the paper and this study",
              13, 0, 0);
    const double left = 330, right = W - 30.0;
    for (size_t k = 0; k < c.rows.size(); ++k) {
      const ModelCheckRow& r = c.rows[k];
      const double y = top + row * (k + 0.5);
      // The range in the middle 60 % of the row's axis, widened for a value beyond it.
      if (!std::isfinite(r.low) || !std::isfinite(r.high)) continue;
      const double span = std::max(r.high - r.low, 1e-6);
      double lo = r.low - 0.33 * span, hi = r.high + 0.33 * span;
      for (double v : {r.paper, r.ours})
        if (std::isfinite(v))
          lo = std::min(lo, v - 0.05 * span), hi = std::max(hi, v + 0.05 * span);
      auto X = [&](double v) { return left + (v - lo) / (hi - lo) * (right - left); };
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      CairoText(cr, left - 12, y, r.label + (r.inside ? "" : "  (outside)"), 11, 1, 0.5, 0,
                !r.inside);
      CairoText(cr, X(r.low), y + 15, Value(r.low), 9, 0.5, 0.5);
      CairoText(cr, X(r.high), y + 15, Value(r.high), 9, 0.5, 0.5);
      cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
      cairo_set_line_width(cr, 1);
      cairo_move_to(cr, left, y), cairo_line_to(cr, right, y), cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.16, 0.34, 0.58);
      cairo_rectangle(cr, X(r.low), y - 6, std::max(1.0, X(r.high) - X(r.low)), 12);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_set_line_width(cr, 2);
      cairo_move_to(cr, X(r.median), y - 6), cairo_line_to(cr, X(r.median), y + 6);
      cairo_stroke(cr);
      if (std::isfinite(r.paper)) {
        cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
        const double x = X(r.paper);
        cairo_move_to(cr, x, y - 9), cairo_line_to(cr, x + 7, y), cairo_line_to(cr, x, y + 9),
            cairo_line_to(cr, x - 7, y), cairo_close_path(cr), cairo_fill(cr);
      }
      if (std::isfinite(r.ours)) {
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_arc(cr, X(r.ours), y, 4, 0, 2 * M_PI), cairo_fill(cr);
      }
    }
    const double ly = H - 22.0;
    cairo_set_source_rgb(cr, 0.16, 0.34, 0.58);
    cairo_rectangle(cr, 20, ly - 5, 24, 10), cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    CairoText(cr, 50, ly, "95 % of simulated studies (white: median)", 11, 0, 0.5);
    cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
    cairo_move_to(cr, 330, ly - 7), cairo_line_to(cr, 336, ly), cairo_line_to(cr, 330, ly + 7),
        cairo_line_to(cr, 324, ly), cairo_close_path(cr), cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    CairoText(cr, 342, ly, "the paper", 11, 0, 0.5);
    cairo_arc(cr, 440, ly, 4, 0, 2 * M_PI), cairo_fill(cr);
    CairoText(cr, 450, ly, "this study", 11, 0, 0.5);
  });
}

}  // namespace

nlohmann::json ModelCheckJson(const ModelCheck& c) {
  nlohmann::json rows = nlohmann::json::array();
  for (const ModelCheckRow& r : c.rows)
    rows.push_back({{"statistic", r.key},
                    {"label", r.label},
                    {"paper", JsonNumber(r.paper)},
                    {"ours", JsonNumber(r.ours)},
                    {"simulated_2_5", JsonNumber(r.low)},
                    {"simulated_median", JsonNumber(r.median)},
                    {"simulated_97_5", JsonNumber(r.high)},
                    {"studies", r.studies},
                    {"paper_inside", r.inside},
                    {"fitted", r.fitted}});
  return {{"model", c.model},
          {"compared_with", c.compared},
          {"inside", Inside(c)},
          {"statistics", rows}};
}

std::string ModelCheckText(const ModelCheck& c) {
  size_t w = 9;
  for (const ModelCheckRow& r : c.rows) w = std::max(w, r.label.size());
  std::string o;
  char b[512];
  std::snprintf(b, sizeof b, "%-*s  %8s  %8s  %8s  %-22s  %s\n", int(w), "statistic", "paper",
                "ours", "median", "simulated 95 % range", "paper inside");
  o += b;
  for (const ModelCheckRow& r : c.rows) {
    const std::string range = "[" + Value(r.low) + ", " + Value(r.high) + "]";
    std::snprintf(b, sizeof b, "%-*s  %8s  %8s  %8s  %-22s  %s\n", int(w), r.label.c_str(),
                  Value(r.paper).c_str(), Value(r.ours).c_str(), Value(r.median).c_str(),
                  range.c_str(), r.inside ? "yes" : "NO");
    o += b;
  }
  o += std::to_string(Inside(c)) + " of " + std::to_string(c.rows.size()) +
       " of the paper's values lie inside the simulated 95 % ranges.\n";
  return o;
}

void AddModelCheckReport(const ModelCheck& c, const fs::path& dir, Document& doc, int* files) {
  doc.Heading("The simulated observer beside the paper");
  doc.Paragraph(c.model + " For each statistic: the paper's value (" + c.compared +
                "), this study's, and the range that 95 % of simulated studies of the same "
                "model and design fall in. " +
                std::to_string(Inside(c)) + " of " + std::to_string(c.rows.size()) +
                " of the paper's values lie inside.");
  DocTable t{{"statistic", "paper", "this study", "simulated median", "simulated 95 % range",
              "paper inside"},
             {},
             {}};
  for (const ModelCheckRow& r : c.rows) {
    t.rows.push_back({r.label + (r.fitted ? "" : " (not fitted)"), Value(r.paper), Value(r.ours),
                      Value(r.median), "[" + Value(r.low) + ", " + Value(r.high) + "]",
                      r.inside ? "yes" : "no"});
    t.highlight.push_back(!r.inside);
  }
  doc.Table(t);
  const std::string svg = ModelCheckFigure(c, true);
  WriteFileAtomically(dir / "model_check.svg", svg), ++*files;
  WriteFileAtomically(dir / "model_check.png", ModelCheckFigure(c, false)), ++*files;
  doc.Figure({"model_check.png", svg,
              "The paper's statistics (red) inside the simulated studies' 95 % ranges (blue)"});
}

}  // namespace facestudy::report
