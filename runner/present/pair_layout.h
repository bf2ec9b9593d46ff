#pragma once
// Where the pair goes on screen, as pure maths (no window): its width from degrees of
// visual angle, and each clip's size in whole framebuffer pixels.
//
// Units: framebuffer pixels (fb_*), window (screen) pixels (win_*), mm, degrees.

#include <string>

#include "runner/protocol/protocol.h"

namespace facestudy::present {

// The pair's size as a protocol asks for it: pair_width_deg degrees of visual angle for
// both clips at viewing_distance_cm; monitor_width_mm (> 0) overrides the monitor's own
// width. pair_width_deg = 0: fitted to the window.
struct PairGeometry {
  double pair_width_deg = 0, viewing_distance_cm = 0, monitor_width_mm = 0;
  static PairGeometry Of(const protocol::Protocol& p) {
    return {p.pair_width_deg, p.viewing_distance_cm, p.monitor_width_mm};
  }
};

// What the monitor reports; 0 where it reports nothing.
struct MonitorGeometry {
  int mode_width_px = 0;  // the video mode's width, screen pixels
  double width_mm = 0;    // physical width
};

// The pair's width on screen from degrees of visual angle.
struct PairSize {
  double width_px = 0;                    // both clips, framebuffer pixels; 0: fit the window
  double shown_deg = 0;                   // what the participant sees (0: unknown)
  std::string note;                       // why the size differs from the protocol's, if it does
  double px_per_mm = 0, distance_mm = 0;  // to recompute shown_deg after rounding
};

// Inputs: the pair's geometry (monitor_width_mm overrides the monitor's own), the
// framebuffer size, the window width in screen pixels
// (HiDPI: fb_w / win_w framebuffer pixels per screen pixel), and the pair's aspect (width /
// height). A pair too wide for the window is shrunk to fit, with a note.
PairSize SizeFromVisualAngle(const PairGeometry& p, const MonitorGeometry& monitor, int fb_w,
                             int fb_h, int win_w, double pair_aspect);

// Each clip as shown: shown_w x shown_h framebuffer pixels, shown_w even (odd widths make
// the decoders' scaling about 10x slower) and the two side by side within fb_w.
struct ClipLayout {
  int shown_w = 2, shown_h = 1;
  double shown_deg = 0;  // the pair's width in degrees after rounding (0: unknown)
};

// The clips (clip_w x clip_h pixels each) at `size`, or fitted to the framebuffer.
ClipLayout LayOutClips(const PairSize& size, int clip_w, int clip_h, int fb_w, int fb_h);

// Framebuffer pixels per image pixel: the pair of clip_w x clip_h clips at `size` (or
// fitted), and the text screen fitted.
double PairScale(const PairSize& size, int clip_w, int clip_h, int fb_w, int fb_h);
double TextScale(int fb_w, int fb_h);

}  // namespace facestudy::present
