#include "runner/present/pair_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "runner/present/display.h"

namespace facestudy::present {

namespace {

// The arrangement's width and height in clip heights, for clips of aspect `ca` (w / h).
struct Extent {
  double w = 0, h = 0;
};
Extent PerClipHeight(const Arrangement& a, double ca) {
  constexpr double kBand = 1.0 / 8, kGap = 1.0 / 16;
  const double q = a.question ? kBand : 0;
  if (a.single) return {ca, 1 + q};
  if (!a.reference) return {2 * ca, 1 + q};
  if (a.between) return {3 * ca + 2 * kGap, 1 + kBand + q};
  return {2 * ca, 2 + kGap + kBand + q};
}

}  // namespace

Arrangement Arrangement::Of(const protocol::Protocol& p) {
  // A band when any question has a prompt: several questions show theirs in turn in it.
  bool band = !p.design.question.empty();
  for (const protocol::Question& q : p.design.questions) band = band || !q.prompt.empty();
  if (p.design.ratings()) return {false, false, false, true};  // the prompts are the rating's
  return {p.design.xab(), p.design.layout == "reference_between", band};
}

TrialLayout ArrangeClips(const Arrangement& a, int w, int h) {
  TrialLayout l;
  const int band = std::max(1, static_cast<int>(std::lround(h / 8.0)));
  const int gap = std::max(1, static_cast<int>(std::lround(h / 16.0)));
  int y = 0;
  l.width = a.single ? w : a.reference && a.between ? 3 * w + 2 * gap : 2 * w;
  if (a.question) l.question = {0, 0, l.width, band}, y = band;
  if (a.single) {
    l.left = {0, y, w, h};  // right stays empty (w == 0)
  } else if (!a.reference) {
    l.left = {0, y, w, h}, l.right = {w, y, w, h};
  } else if (a.between) {
    l.label = {w + gap, y, w, band};
    y += band;
    l.left = {0, y, w, h}, l.reference = {w + gap, y, w, h}, l.right = {2 * w + 2 * gap, y, w, h};
  } else {
    l.label = {w / 2, y, w, band};
    y += band;
    l.reference = {w / 2, y, w, h};
    y += h + gap;
    l.left = {0, y, w, h}, l.right = {w, y, w, h};
  }
  l.height = y + h;
  return l;
}

double MaxPairWidth(const Arrangement& a, double clip_aspect, int fb_w, int fb_h) {
  const Extent e = PerClipHeight(a, clip_aspect);
  return 2 * clip_aspect * std::min(fb_w / e.w, fb_h / e.h);
}

PairSize SizeFromVisualAngle(const PairGeometry& p, const MonitorGeometry& monitor, int fb_w,
                             int fb_h, int win_w, double pair_aspect, const Arrangement& a) {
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
  const double fit = a.plain_pair() ? std::min(double(fb_w), double(fb_h) * pair_aspect)
                                    : MaxPairWidth(a, pair_aspect / 2, fb_w, fb_h);
  if (s.width_px > fit) {
    char b[256];
    std::snprintf(b, sizeof b,
                  "%.1f degrees need %.0f px, the window has room for %.0f: the pair is shown "
                  "smaller",
                  p.pair_width_deg, s.width_px, fit);
    s.note = b;
    s.width_px = fit;
  }
  s.px_per_mm = px_per_mm, s.distance_mm = d_mm;  // shown_deg follows from the whole pixels
  return s;
}

double PairScale(const PairSize& size, int clip_w, int clip_h, int fb_w, int fb_h,
                 const Arrangement& a) {
  const double cw = 2.0 * clip_w, ch = clip_h;
  if (size.width_px > 0) return size.width_px / cw;
  if (a.plain_pair()) return std::min(fb_w / cw, fb_h / ch);
  return MaxPairWidth(a, double(clip_w) / clip_h, fb_w, fb_h) / cw;
}

double TextScale(int fb_w, int fb_h) {
  return std::min(fb_w / double(kTextWidth), fb_h / double(kTextHeight));
}

void TextPoint(int fb_w, int fb_h, double fx, double fy, double* tx, double* ty) {
  const double s = TextScale(fb_w, fb_h);
  *tx = (fx - (fb_w - kTextWidth * s) / 2) / s;
  *ty = (fy - (fb_h - kTextHeight * s) / 2) / s;
}

ClipLayout LayOutClips(const PairSize& size, int clip_w, int clip_h, int fb_w, int fb_h,
                       const Arrangement& a) {
  ClipLayout l;
  const double scale = PairScale(size, clip_w, clip_h, fb_w, fb_h, a);
  l.shown_w = 2 * static_cast<int>(std::lround(clip_w * scale / 2));
  if (2 * l.shown_w > fb_w) l.shown_w -= 2;
  l.shown_w = std::max(2, l.shown_w);
  l.shown_h = std::max(1, static_cast<int>(std::lround(clip_h * scale)));
  // Whole pixels (the bands and gaps rounded) may overflow the window by a pixel or two.
  while (!a.plain_pair() && l.shown_w > 2) {
    const TrialLayout t = ArrangeClips(a, l.shown_w, l.shown_h);
    if (t.width <= fb_w && t.height <= fb_h) break;
    l.shown_w -= 2;
    l.shown_h = std::max(1, static_cast<int>(std::lround(double(l.shown_w) * clip_h / clip_w)));
  }
  if (size.px_per_mm > 0)
    l.shown_deg =
        2 * std::atan(2.0 * l.shown_w / size.px_per_mm / 2 / size.distance_mm) * 180 / M_PI;
  return l;
}

}  // namespace facestudy::present
