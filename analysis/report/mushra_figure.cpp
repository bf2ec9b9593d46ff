#include "analysis/report/mushra_figure.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "analysis/report/cairo_canvas.h"
#include "facestudy/common/atomic_output.h"

namespace facestudy::report {

namespace {

constexpr int kPanelW = 460, kPanelH = 360, kLeft = 96, kBottom = 88, kTop = 34;
constexpr const char* kBands[] = {"Bad", "Poor", "Fair", "Good", "Excellent"};

double Quantile(const std::vector<double>& sorted, double p) {
  const double h = (static_cast<double>(sorted.size()) - 1) * p;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// One question's panel with its origin at (x0, 0): boxes of `by_condition` in `order`.
void DrawPanel(cairo_t* cr, double x0, const std::string& question,
               const std::vector<std::string>& order,
               const std::map<std::string, std::vector<double>>& by_condition) {
  const double w = kPanelW - kLeft - 16, h = kPanelH - kTop - kBottom;
  auto y_of = [&](double v) { return kTop + h * (1 - v / 100); };
  cairo_set_source_rgb(cr, 0, 0, 0);
  CairoText(cr, x0 + kPanelW / 2.0, 16, question, 14, 0.5, 0.5, 0, true);
  for (int b = 0; b < 5; ++b) {  // the scale's bands, shaded in turn, labelled at the left
    const double top = y_of(20.0 * (b + 1)), bottom = y_of(20.0 * b);
    const double shade = b % 2 ? 0.93 : 0.97;
    cairo_set_source_rgb(cr, shade, shade, shade);
    cairo_rectangle(cr, x0 + kLeft, top, w, bottom - top);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    CairoText(cr, x0 + kLeft - 30, (top + bottom) / 2, kBands[b], 11, 1, 0.5);
  }
  for (int v = 0; v <= 100; v += 20)  // the scale's numbers at the bands' edges
    CairoText(cr, x0 + kLeft - 6, y_of(v), std::to_string(v), 10, 1, 0.5);
  const double slot = w / static_cast<double>(std::max<size_t>(1, order.size()));
  for (size_t k = 0; k < order.size(); ++k) {
    const auto found = by_condition.find(order[k]);
    const double cx = x0 + kLeft + slot * (k + 0.5), half = std::min(18.0, slot * 0.3);
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (static_cast<double>(order[k].size()) * 6.2 > slot)  // a long name, slanted
      CairoText(cr, cx + 4, kTop + h + 8, order[k], 11, 1, 0, -M_PI / 6);
    else
      CairoText(cr, cx, kTop + h + 8, order[k], 11, 0.5, 0);
    if (found == by_condition.end() || found->second.empty()) continue;
    const BoxStats s = BoxOf(found->second);
    cairo_set_line_width(cr, 1.2);
    cairo_move_to(cr, cx, y_of(s.low)), cairo_line_to(cr, cx, y_of(s.q1));
    cairo_move_to(cr, cx, y_of(s.q3)), cairo_line_to(cr, cx, y_of(s.high));
    for (double v : {s.low, s.high})
      cairo_move_to(cr, cx - half / 2, y_of(v)), cairo_line_to(cr, cx + half / 2, y_of(v));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.55, 0.7, 0.9);
    cairo_rectangle(cr, cx - half, y_of(s.q3), 2 * half, y_of(s.q1) - y_of(s.q3));
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_stroke(cr);
    cairo_set_line_width(cr, 2.5);
    cairo_move_to(cr, cx - half, y_of(s.median)), cairo_line_to(cr, cx + half, y_of(s.median));
    cairo_stroke(cr);
    for (double v : s.outliers) {
      cairo_arc(cr, cx, y_of(v), 2.5, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
}

}  // namespace

BoxStats BoxOf(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  BoxStats s;
  s.q1 = Quantile(values, 0.25), s.median = Quantile(values, 0.5), s.q3 = Quantile(values, 0.75);
  const double reach = 1.5 * (s.q3 - s.q1);
  s.low = s.q1, s.high = s.q3;
  for (double v : values) {
    if (v < s.q1 - reach || v > s.q3 + reach)
      s.outliers.push_back(v);
    else
      s.low = std::min(s.low, v), s.high = std::max(s.high, v);
  }
  return s;
}

void WriteMushraFigure(const study::RatingsTable& t, const std::filesystem::path& stem) {
  const int width = kPanelW * static_cast<int>(std::max<size_t>(1, t.questions.size()));
  auto draw = [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (size_t q = 0; q < t.questions.size(); ++q) {
      std::map<std::string, std::vector<double>> by_condition;
      for (const study::Rating& r : t.ratings)
        if (r.question == t.questions[q])
          by_condition[r.condition].push_back(std::clamp(r.value, 0.0, 100.0));
      DrawPanel(cr, kPanelW * static_cast<double>(q), t.questions[q], t.conditions, by_condition);
    }
  };
  WriteFileAtomically(stem.string() + ".png", RenderCairo(false, width, kPanelH, draw));
  WriteFileAtomically(stem.string() + ".svg", RenderCairo(true, width, kPanelH, draw));
}

}  // namespace facestudy::report
