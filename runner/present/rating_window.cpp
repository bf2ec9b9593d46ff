#include "runner/present/rating_window.h"

#include <algorithm>
#include <cmath>

namespace facestudy::present {

namespace {

constexpr int kMargin = 30, kPromptH = 40, kRowH = 70, kGap = 10, kBlockH = 190;
constexpr int kSubmitW = 220, kSubmitH = 56, kSideLabelW = 140;

// The screen as BGRA pixels, rows top-down, with its drawing operations.
struct Canvas {
  std::vector<uint8_t> px;
  void Fill(const Rect& r, uint8_t grey) {
    for (int y = std::max(0, r.y); y < std::min(kTextHeight, r.y + r.h); ++y)
      for (int x = std::max(0, r.x); x < std::min(kTextWidth, r.x + r.w); ++x) {
        uint8_t* p = &px[(static_cast<size_t>(y) * kTextWidth + x) * 4];
        p[0] = p[1] = p[2] = grey;
      }
  }
  void Frame(const Rect& r, uint8_t grey) {
    Fill({r.x, r.y, r.w, 2}, grey), Fill({r.x, r.y + r.h - 2, r.w, 2}, grey);
    Fill({r.x, r.y, 2, r.h}, grey), Fill({r.x + r.w - 2, r.y, 2, r.h}, grey);
  }
  // `label` (premultiplied BGRA, r.w x r.h) blended over the rectangle.
  void Blend(const Rect& r, const std::vector<uint8_t>& label) {
    for (int y = 0; y < r.h; ++y)
      for (int x = 0; x < r.w; ++x) {
        const int X = r.x + x, Y = r.y + y;
        if (X < 0 || Y < 0 || X >= kTextWidth || Y >= kTextHeight) continue;
        const uint8_t* s = &label[(static_cast<size_t>(y) * r.w + x) * 4];
        uint8_t* d = &px[(static_cast<size_t>(Y) * kTextWidth + X) * 4];
        for (int c = 0; c < 3; ++c) d[c] = static_cast<uint8_t>(s[c] + d[c] * (255 - s[3]) / 255);
      }
  }
};

bool Inside(const Rect& r, double x, double y) {
  return r.w > 0 && x >= r.x && x < r.x + r.w && y >= r.y && y < r.y + r.h;
}

std::string PointText(const protocol::Scale& s, size_t i) {
  const std::string n = std::to_string(s.lowest + static_cast<int>(i));
  return i < s.labels.size() ? n + " " + s.labels[i] : n;
}

std::vector<uint8_t> Draw(const TextRenderer& text, const double bg[3],
                          const std::vector<protocol::Question>& qs, const RatingLayout& l,
                          const std::vector<double>& values, bool complete) {
  Canvas c{text.Render("", bg)};
  for (size_t q = 0; q < qs.size(); ++q) {
    const RatingQuestionLayout& ql = l.questions[q];
    const protocol::Scale& s = qs[q].scale;
    const std::string prompt = qs[q].prompt.empty() ? qs[q].id : qs[q].prompt;
    c.Blend(ql.prompt, text.RenderLabel(prompt, ql.prompt.w, ql.prompt.h));
    for (size_t i = 0; i < ql.points.size(); ++i) {
      const Rect& r = ql.points[i];
      const bool chosen = !std::isnan(values[q]) && values[q] == s.lowest + static_cast<int>(i);
      if (chosen) c.Fill(r, 170);
      c.Frame(r, 235);
      c.Blend({r.x + 4, r.y + 14, r.w - 8, r.h - 28},
              text.RenderLabel(PointText(s, i), r.w - 8, r.h - 28));
    }
    if (ql.bar.w > 0) {
      c.Fill({ql.bar.x, ql.bar.y + ql.bar.h / 2 - 3, ql.bar.w, 6}, 220);
      if (!std::isnan(values[q])) {
        const int x = ql.bar.x + static_cast<int>(
                                     std::lround((values[q] - s.min) / (s.max - s.min) * ql.bar.w));
        c.Fill({x - 5, ql.bar.y, 10, ql.bar.h}, 255);
      }
      c.Blend(ql.low_label, text.RenderLabel(s.labels.size() > 0 ? s.labels[0] : "", ql.low_label.w,
                                             ql.low_label.h));
      c.Blend(ql.high_label, text.RenderLabel(s.labels.size() > 1 ? s.labels[1] : "",
                                              ql.high_label.w, ql.high_label.h));
    }
  }
  c.Frame(l.submit, complete ? 255 : 150);
  c.Blend({l.submit.x + 4, l.submit.y + 10, l.submit.w - 8, l.submit.h - 20},
          text.RenderLabel(complete ? "Submit" : "(rate first)", l.submit.w - 8, l.submit.h - 20));
  return std::move(c.px);
}

}  // namespace

RatingLayout LayOutRating(const std::vector<protocol::Question>& qs) {
  RatingLayout l;
  const int n = static_cast<int>(qs.size());
  int y = (kTextHeight - (n * kBlockH + kSubmitH)) / 2;
  const int width = kTextWidth - 2 * kMargin;
  for (const protocol::Question& q : qs) {
    RatingQuestionLayout ql;
    ql.prompt = {kMargin, y, width, kPromptH};
    const int row = y + kPromptH + 20;
    if (q.scale.kind == "categories") {
      const int k = std::max(1, q.scale.points);
      const int w = (width - kGap * (k - 1)) / k;
      for (int i = 0; i < k; ++i) ql.points.push_back({kMargin + i * (w + kGap), row, w, kRowH});
    } else {
      ql.low_label = {kMargin, row + (kRowH - kPromptH) / 2, kSideLabelW, kPromptH};
      ql.high_label = {kTextWidth - kMargin - kSideLabelW, ql.low_label.y, kSideLabelW, kPromptH};
      ql.bar = {kMargin + kSideLabelW + kGap, row, width - 2 * (kSideLabelW + kGap), kRowH};
    }
    l.questions.push_back(ql);
    y += kBlockH;
  }
  l.submit = {(kTextWidth - kSubmitW) / 2, y, kSubmitW, kSubmitH};
  return l;
}

bool ValueAt(const protocol::Scale& s, const RatingQuestionLayout& l, double x, double y,
             double* value) {
  for (size_t i = 0; i < l.points.size(); ++i)
    if (Inside(l.points[i], x, y)) {
      *value = s.lowest + static_cast<int>(i);
      return true;
    }
  if (!Inside(l.bar, x, y)) return false;
  const double f = std::clamp((x - l.bar.x) / l.bar.w, 0.0, 1.0);
  *value = s.min + f * (s.max - s.min);
  return true;
}

WindowRating AskRating(Display& display, Pacer& pacer, const TextRenderer& text, const double bg[3],
                       const std::vector<protocol::Question>& qs) {
  const RatingLayout l = LayOutRating(qs);
  std::vector<double> values(qs.size(), std::nan(""));
  WindowRating out;
  out.ratings.resize(qs.size());
  input::InputQueue& in = display.input();
  in.keys.clear(), in.clicks.clear();
  bool dirty = true;
  Clock::time_point shown{};
  auto since = [&](Clock::time_point t) {
    return std::chrono::duration<double>(t - shown).count();
  };
  auto set = [&](size_t q, double v, Clock::time_point t) {
    if (std::isnan(out.ratings[q].first_move_s)) out.ratings[q].first_move_s = since(t);
    values[q] = v, dirty = true;
  };
  while (true) {
    const bool complete =
        std::none_of(values.begin(), values.end(), [](double v) { return std::isnan(v); });
    if (dirty) display.UploadText(Draw(text, bg, qs, l, values, complete)), dirty = false;
    display.Draw(false, true, 0);
    const SwapTime t = pacer.Swap();
    if (shown == Clock::time_point{}) shown = t.time;
    display.Poll();
    if (display.Closed()) return {{}, true};
    bool submit = false;
    Clock::time_point when{};
    for (; !in.clicks.empty(); in.clicks.pop_front()) {
      const input::Click& c = in.clicks.front();
      double v = 0;
      for (size_t q = 0; q < qs.size(); ++q)
        if (ValueAt(qs[q].scale, l.questions[q], c.x, c.y, &v)) set(q, v, c.time);
      if (Inside(l.submit, c.x, c.y)) submit = true, when = c.time;
    }
    for (; !in.keys.empty(); in.keys.pop_front()) {
      const input::KeyEvent& k = in.keys.front();
      if (k.key == "ESCAPE") return {{}, true};
      if (k.key == "ENTER") submit = true, when = k.time;
      if (k.key.size() != 1 || !std::isdigit(static_cast<unsigned char>(k.key[0]))) continue;
      for (size_t q = 0; q < qs.size(); ++q)
        if (std::isnan(values[q]) && qs[q].scale.kind == "categories") {
          const int d = k.key[0] - '0';
          if (qs[q].scale.Takes(d)) set(q, d, k.time);
          break;
        }
    }
    const bool ready =
        std::none_of(values.begin(), values.end(), [](double v) { return std::isnan(v); });
    if (submit && ready) {
      for (size_t q = 0; q < qs.size(); ++q) {
        out.ratings[q].question = qs[q].id;
        out.ratings[q].value = values[q];
        out.ratings[q].submit_s = since(when);
      }
      return out;
    }
  }
}

}  // namespace facestudy::present
