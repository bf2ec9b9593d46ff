#pragma once
// Where a trial's clips go on screen, as pure maths (no window): the pair's width from
// degrees of visual angle, each clip's size in whole framebuffer pixels, and the
// arrangement of a pair or of an XAB trial's three clips with their text bands.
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

// How a trial's clips are arranged, by the rules the page's trialLayout
// (runner/web/page/logic.js) follows too: a pair side by side; an XAB trial's reference
// centred above its two candidates ("reference_above", a gap of h/16 between the rows) or
// between them in one row ("reference_between", gaps of h/16), with a band for its label
// ("Reference") right above it; and, when any of the design's questions has a prompt, a
// band for the question being asked above everything. A band is h/8 high, h a clip's height. Every
// clip has one size.
struct Arrangement {
  bool reference = false;  // an XAB trial: the reference is a third clip
  bool between = false;    // reference_between (else reference_above)
  bool question = false;   // a band for the trial's questions (each prompt in turn)
  bool single = false;     // a rating trial's one clip (acr), centred; no right clip
  static Arrangement Of(const protocol::Protocol& p);
  bool plain_pair() const { return !reference && !question && !single; }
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
// (HiDPI: fb_w / win_w framebuffer pixels per screen pixel), the pair's aspect (width /
// height) and the arrangement it is shown in. A pair whose arrangement is too big for the
// window is shrunk to fit, with a note. In an XAB trial the pair is its two candidates.
PairSize SizeFromVisualAngle(const PairGeometry& p, const MonitorGeometry& monitor, int fb_w,
                             int fb_h, int win_w, double pair_aspect, const Arrangement& a = {});

// A rectangle in framebuffer pixels, from the arrangement's (or window's) top-left,
// y down. w == 0: none.
struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};

// Where each part of a trial goes, its top-left at (0, 0).
struct TrialLayout {
  Rect left, right, reference;  // the clips; reference.w == 0 for a pair
  Rect question, label;         // the bands: the question, the reference's label
  int width = 0, height = 0;    // the whole arrangement
};

// The arrangement of clips shown w x h pixels each.
TrialLayout ArrangeClips(const Arrangement& a, int w, int h);

// Each clip as shown: shown_w x shown_h framebuffer pixels, shown_w even (odd widths make
// the decoders' scaling about 10x slower) and the whole arrangement within fb_w x fb_h.
struct ClipLayout {
  int shown_w = 2, shown_h = 1;
  double shown_deg = 0;  // the pair's width in degrees after rounding (0: unknown)
};

// The clips (clip_w x clip_h pixels each) at `size` (the pair: two candidates side by
// side), or fitted to the framebuffer, in arrangement `a`.
ClipLayout LayOutClips(const PairSize& size, int clip_w, int clip_h, int fb_w, int fb_h,
                       const Arrangement& a = {});

// Framebuffer pixels per image pixel: clips of clip_w x clip_h at `size` (or fitted, the
// whole arrangement within the framebuffer), and the text screen fitted.
double PairScale(const PairSize& size, int clip_w, int clip_h, int fb_w, int fb_h,
                 const Arrangement& a = {});
double TextScale(int fb_w, int fb_h);
// Framebuffer pixel (fx, fy) (from its top-left) in the text screen's pixels (kTextWidth x
// kTextHeight, shown at TextScale and centred), for the clicks of a rating screen.
void TextPoint(int fb_w, int fb_h, double fx, double fy, double* tx, double* ty);

// The widest pair (two clips side by side, framebuffer pixels) whose arrangement fits in
// fb_w x fb_h, for clips of aspect clip_aspect (width / height).
double MaxPairWidth(const Arrangement& a, double clip_aspect, int fb_w, int fb_h);

}  // namespace facestudy::present
