#include "analysis/report/line_plot.h"

#include "analysis/report/cairo_canvas.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "facestudy/common/ascii.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"

namespace facestudy::report {

namespace {

// A palette of 20 distinguishable colours (Tableau 20 order).
const double kPalette[][3] = {
    {0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
    {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50},
    {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}, {0.68, 0.78, 0.91}, {1.00, 0.73, 0.47},
    {0.60, 0.87, 0.54}, {1.00, 0.60, 0.59}, {0.77, 0.69, 0.84}, {0.77, 0.61, 0.58},
    {0.97, 0.71, 0.82}, {0.78, 0.78, 0.78}, {0.86, 0.86, 0.55}, {0.62, 0.85, 0.90}};

double NiceStep(double range, int ticks) {
  const double raw = range / std::max(1, ticks);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

// Text anchored at (x, y) (cairo_canvas.h).
void Text(cairo_t* cr, double x, double y, const std::string& s, double size, double align_x = 0.0,
          double align_y = 0.0, bool bold = false) {
  CairoText(cr, x, y, s, size, align_x, align_y, 0, bold);
}

// One panel's place on the page and its data ranges.
struct PanelFrame {
  double left, y0, pw, ph, xmin, xmax, ymin, ymax;
  double X(double v) const { return left + (v - xmin) / (xmax - xmin) * pw; }
  double Y(double v) const { return y0 + ph - (v - ymin) / (ymax - ymin) * ph; }
};

// Grid, ticks, frame, title and axis labels.
void DrawAxes(cairo_t* cr, const Panel& p, const PanelFrame& f) {
  const double left = f.left, y0 = f.y0, pw = f.pw, ph = f.ph, xmin = f.xmin, xmax = f.xmax,
               ymin = f.ymin, ymax = f.ymax;
  auto X = [&](double v) { return f.X(v); };
  auto Y = [&](double v) { return f.Y(v); };
  cairo_set_line_width(cr, 1);
  const double ys = NiceStep(ymax - ymin, 5), xs = NiceStep(xmax - xmin, 10);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  for (double v = std::ceil(ymin / ys) * ys; v <= ymax + 1e-9; v += ys) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, left, Y(v)), cairo_line_to(cr, left + pw, Y(v)), cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    char b[32];
    std::snprintf(b, sizeof b, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
    Text(cr, left - 6, Y(v), b, 11, 1.0, 0.5);
  }
  for (double v = std::ceil(xmin / xs) * xs; v <= xmax + 1e-9; v += xs) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    Text(cr, X(v), y0 + ph + 6, b, 11, 0.5, 1.0);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, left, y0, pw, ph);
  cairo_stroke(cr);
  Text(cr, left, y0 - 6, p.title, 13, 0.0, 0.0, true);
  Text(cr, left + pw / 2, y0 + ph + 22, p.x_label, 12, 0.5, 1.0);
  cairo_save(cr);
  cairo_translate(cr, 18, y0 + ph / 2);
  cairo_rotate(cr, -M_PI / 2);
  Text(cr, 0, 0, p.y_label, 12, 0.5, 0.5);
  cairo_restore(cr);
}

// The series as lines (clipped to the panel, broken at missing values), then the legend.
void DrawSeries(cairo_t* cr, const Panel& p, const PanelFrame& f) {
  const double left = f.left, y0 = f.y0, pw = f.pw, ph = f.ph;
  auto X = [&](double v) { return f.X(v); };
  auto Y = [&](double v) { return f.Y(v); };
  cairo_save(cr);
  cairo_rectangle(cr, left, y0, pw, ph);
  cairo_clip(cr);
  cairo_set_line_width(cr, 1.6);
  for (size_t si = 0; si < p.series.size(); ++si) {
    const auto& s = p.series[si];
    const double* c = kPalette[si % 20];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    bool pen = false;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) {
        pen = false;
        continue;
      }
      if (pen)
        cairo_line_to(cr, X(s.x[i]), Y(s.y[i]));
      else
        cairo_move_to(cr, X(s.x[i]), Y(s.y[i])), pen = true;
    }
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  const double row = std::min(16.0, ph / std::max<size_t>(1, p.series.size()));
  for (size_t si = 0; si < p.series.size(); ++si) {
    const double* c = kPalette[si % 20];
    const double ly = y0 + 6 + row * si;
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_rectangle(cr, left + pw + 10, ly, 14, std::max(3.0, row - 5));
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    Text(cr, left + pw + 30, ly + std::max(3.0, row - 5) / 2, p.series[si].label,
         std::min(11.0, row - 2), 0.0, 0.5);
  }
}

void Draw(cairo_t* cr, const std::vector<Panel>& panels, int width, int height) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  for (const auto& p : panels)
    for (const auto& s : p.series)
      for (double v : s.x) xmin = std::min(xmin, v), xmax = std::max(xmax, v);
  if (!(xmax > xmin)) xmin = 0, xmax = 1;
  const double left = 70, right = 120, top = 20, gap = 50, bottom = 45;
  const double ph = (height - top - bottom - gap * (static_cast<double>(panels.size()) - 1)) /
                    std::max<size_t>(1, panels.size());
  const double pw = width - left - right;
  for (size_t pi = 0; pi < panels.size(); ++pi) {
    const Panel& p = panels[pi];
    const double y0 = top + pi * (ph + gap);
    double ymin = 0, ymax = 0;
    for (const auto& s : p.series)
      for (double v : s.y)
        if (std::isfinite(v)) ymin = std::min(ymin, v), ymax = std::max(ymax, v);
    if (!(ymax > ymin)) ymax = ymin + 1;
    ymax += 0.05 * (ymax - ymin);
    const PanelFrame f{left, y0, pw, ph, xmin, xmax, ymin, ymax};
    DrawAxes(cr, p, f);
    DrawSeries(cr, p, f);
  }
}

}  // namespace

void WriteLinePanels(const std::vector<Panel>& panels, const std::filesystem::path& path, int width,
                     int height) {
  const std::string ext = LowerExtension(path);
  if (ext != ".png" && ext != ".svg")
    throw InputError(path.string(), 0, "plots are written as .png or .svg");
  const std::string bytes = RenderCairo(ext == ".svg", width, height,
                                        [&](cairo_t* cr) { Draw(cr, panels, width, height); });
  WriteFileAtomically(path, bytes);
}

}  // namespace facestudy::report
