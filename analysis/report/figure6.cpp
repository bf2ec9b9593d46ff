#include "analysis/report/figure6.h"
#include "analysis/report/tail_words.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/report/cairo_canvas.h"
#include "facestudy/common/number_text.h"

namespace facestudy::report {

namespace {

// The average head speed per expression as a line with dots, on the right axis (0 to
// smax mm/s).
void DrawHeadSpeed(cairo_t* cr, const study::StudyResults& r, double W, double left, double top,
                   double pw, double ph, double slot, double smax) {
  const int E = static_cast<int>(r.per_expression.size());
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
  for (double v = 0; v <= smax; v += step)
    CairoText(cr, left + pw + 6, S(v), ReportNumber("%g", v), 11, 0, 0.5);
  CairoText(cr, W - 14, top + ph / 2, "head speed (mm/s)", 12, 0.5, 0.5, -M_PI / 2);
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
    if (i % 2 == 0) CairoText(cr, left - 6, Y(v), ReportNumber("%.1f", v), 11, 1, 0.5);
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
    CairoText(cr, cx, Y(0) + 8, x.expression, 11, 1.0, 0.5, -M_PI / 3);
  }
  // Chance.
  cairo_set_source_rgb(cr, 0.5, 0.1, 0.1);
  const double dash[] = {5, 4};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_move_to(cr, left, Y(0.5)), cairo_line_to(cr, left + pw, Y(0.5)), cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  if (speed) DrawHeadSpeed(cr, r, W, left, top, pw, ph, slot, smax);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_stroke(cr);
  CairoText(cr, 18, top + ph / 2, "preference for " + r.condition_a, 12, 0.5, 0.5, -M_PI / 2);
  CairoText(cr, left, 22,
            "Mean preference for " + r.condition_a + " (+-SEM); light bars: p < .05 " +
                TailedWord(r.tail) + "; dashed: chance",
            13, 0, 0);
}

}  // namespace

std::string Figure6(const study::StudyResults& r, bool svg) {
  const int W = 900, H = 520;
  return RenderCairo(svg, W, H, [&](cairo_t* cr) { DrawFigure6(cr, r, W, H); });
}

}  // namespace facestudy::report
