#include "runner/present/pair_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "runner/present/display.h"

namespace facestudy::present {

PairSize SizeFromVisualAngle(const PairGeometry& p, const MonitorGeometry& monitor, int fb_w,
                             int fb_h, int win_w, double pair_aspect) {
  PairSize s;
  if (p.pair_width_deg <= 0) return s;
  const double monitor_mm = p.monitor_width_mm > 0 ? p.monitor_width_mm : monitor.width_mm;
  if (monitor_mm <= 0 || monitor.mode_width_px <= 0) {
    s.note =
        "the monitor does not report its size; set monitor_width_mm in [display]: the pair "
        "is fitted to the window";
    return s;
  }
  // Screen pixels per mm, then framebuffer pixels (HiDPI) per screen pixel.
  const double px_per_mm =
      monitor.mode_width_px / monitor_mm * (win_w > 0 ? double(fb_w) / win_w : 1.0);
  const double d_mm = p.viewing_distance_cm * 10;
  const double width_mm = 2 * d_mm * std::tan(p.pair_width_deg * M_PI / 360);
  s.width_px = width_mm * px_per_mm;
  const double fit = std::min(double(fb_w), double(fb_h) * pair_aspect);
  if (s.width_px > fit) {
    char b[256];
    std::snprintf(b, sizeof b,
                  "%.1f degrees need %.0f px, the window has %.0f: the pair is shown smaller",
                  p.pair_width_deg, s.width_px, fit);
    s.note = b;
    s.width_px = fit;
  }
  s.px_per_mm = px_per_mm, s.distance_mm = d_mm;  // shown_deg follows from the whole pixels
  return s;
}

double PairScale(const PairSize& size, int clip_w, int clip_h, int fb_w, int fb_h) {
  const double cw = 2.0 * clip_w, ch = clip_h;
  if (size.width_px > 0) return size.width_px / cw;
  return std::min(fb_w / cw, fb_h / ch);
}

double TextScale(int fb_w, int fb_h) {
  return std::min(fb_w / double(kTextWidth), fb_h / double(kTextHeight));
}

ClipLayout LayOutClips(const PairSize& size, int clip_w, int clip_h, int fb_w, int fb_h) {
  ClipLayout l;
  const double scale = PairScale(size, clip_w, clip_h, fb_w, fb_h);
  l.shown_w = 2 * static_cast<int>(std::lround(clip_w * scale / 2));
  if (2 * l.shown_w > fb_w) l.shown_w -= 2;
  l.shown_w = std::max(2, l.shown_w);
  l.shown_h = std::max(1, static_cast<int>(std::lround(clip_h * scale)));
  if (size.px_per_mm > 0)
    l.shown_deg =
        2 * std::atan(2.0 * l.shown_w / size.px_per_mm / 2 / size.distance_mm) * 180 / M_PI;
  return l;
}

}  // namespace facestudy::present
