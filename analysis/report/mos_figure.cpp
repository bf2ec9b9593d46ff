#include "analysis/report/mos_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "analysis/report/cairo_canvas.h"
#include "facestudy/common/atomic_output.h"

namespace facestudy::report {

namespace {

constexpr int kPanelW = 420, kPanelH = 340, kLeft = 56, kBottom = 88, kTop = 34;

// One question's panel with its origin at (x0, 0).
void DrawPanel(cairo_t* cr, double x0, const std::string& question,
               const std::vector<const study::Mos*>& bars, double lo, double hi) {
  const double w = kPanelW - kLeft - 16, h = kPanelH - kTop - kBottom;
  auto y_of = [&](double v) { return kTop + h * (1 - (v - lo) / (hi - lo)); };
  cairo_set_source_rgb(cr, 0, 0, 0);
  CairoText(cr, x0 + kPanelW / 2.0, 16, question, 14, 0.5, 0.5, 0, true);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 1);
  for (int k = 0; k <= 4; ++k) {  // the scale's gridlines and labels
    const double v = lo + (hi - lo) * k / 4, y = y_of(v);
    cairo_move_to(cr, x0 + kLeft, y), cairo_line_to(cr, x0 + kLeft + w, y);
    cairo_stroke(cr);
    char b[16];
    std::snprintf(b, sizeof b, "%g", std::round(v * 100) / 100);
    cairo_set_source_rgb(cr, 0, 0, 0);
    CairoText(cr, x0 + kLeft - 6, y, b, 11, 1, 0.5);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  }
  const double slot = w / static_cast<double>(std::max<size_t>(1, bars.size()));
  for (size_t k = 0; k < bars.size(); ++k) {
    const study::Mos& m = *bars[k];
    const double cx = x0 + kLeft + slot * (k + 0.5);
    cairo_set_source_rgb(cr, 0.35, 0.55, 0.8);
    cairo_rectangle(cr, cx - slot * 0.3, y_of(m.mean), slot * 0.6, y_of(lo) - y_of(m.mean));
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (std::isfinite(m.ci_low)) {  // the interval's whisker
      cairo_set_line_width(cr, 1.5);
      cairo_move_to(cr, cx, y_of(m.ci_low)), cairo_line_to(cr, cx, y_of(m.ci_high));
      for (double v : {m.ci_low, m.ci_high})
        cairo_move_to(cr, cx - 6, y_of(v)), cairo_line_to(cr, cx + 6, y_of(v));
      cairo_stroke(cr);
    }
    if (static_cast<double>(m.condition.size()) * 6.2 > slot)  // a long name, slanted
      CairoText(cr, cx + 4, kTop + h + 8, m.condition, 11, 1, 0, -M_PI / 6);
    else
      CairoText(cr, cx, kTop + h + 8, m.condition, 11, 0.5, 0);
  }
  CairoText(cr, x0 + 14, kTop + h / 2, "MOS (95 % interval)", 11, 0.5, 0.5, -M_PI / 2);
}

}  // namespace

void WriteMosFigure(const study::RatingsTable& t, const std::vector<study::Mos>& mos,
                    const std::filesystem::path& stem) {
  double lo = 1e300, hi = -1e300;
  for (const study::Rating& r : t.ratings) lo = std::min(lo, r.value), hi = std::max(hi, r.value);
  if (!(hi > lo)) hi = lo + 1;
  const int width = kPanelW * static_cast<int>(t.questions.size());
  auto draw = [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (size_t q = 0; q < t.questions.size(); ++q) {
      std::vector<const study::Mos*> bars;
      for (const study::Mos& m : mos)
        if (m.question == t.questions[q] && m.item.empty()) bars.push_back(&m);
      DrawPanel(cr, kPanelW * static_cast<double>(q), t.questions[q], bars, lo, hi);
    }
  };
  WriteFileAtomically(stem.string() + ".png", RenderCairo(false, width, kPanelH, draw));
  WriteFileAtomically(stem.string() + ".svg", RenderCairo(true, width, kPanelH, draw));
}

}  // namespace facestudy::report
