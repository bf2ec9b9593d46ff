#pragma once
// A rating trial's rating screen in the lab window (an acr design): every question of the
// design, at most kMaxWindowQuestions, drawn on the text screen (kTextWidth x kTextHeight
// pixels, y down) with the window's text renderer: its prompt, then a categorical scale
// as a row of boxes, one per point, the lowest on the left, each with its number and
// label, or a slider as a bar between its two ends' labels with a mark where it is set;
// under them a Submit box. A click (input::Click) on a box picks its point, a click on a
// bar sets the slider there; a digit key picks that point of the first categorical
// question not yet answered; Submit (a click, or Enter) ends the screen once every
// question has a value. Escape ends it unanswered. Talks to the window only through
// Display, so it runs against a fake one in the tests.

#include <string>
#include <vector>

#include "runner/present/display.h"
#include "runner/present/pacer.h"
#include "runner/present/pair_layout.h"
#include "runner/present/text_renderer.h"
#include "runner/protocol/protocol.h"
#include "runner/protocol/rating_reader.h"
#include "runner/store/study_store.h"

namespace facestudy::present {

inline constexpr int kMaxWindowQuestions = protocol::kMaxWindowRatingQuestions;

// Where a question's parts go, text screen pixels.
struct RatingQuestionLayout {
  Rect prompt;
  std::vector<Rect> points;  // a categorical scale's, the lowest first; empty for a slider
  Rect bar;                  // a slider's; w == 0 for a categorical scale
  Rect low_label, high_label;
};

struct RatingLayout {
  std::vector<RatingQuestionLayout> questions;
  Rect submit;
};

// The screen of `questions` (1 to kMaxWindowQuestions, each with a rating scale).
RatingLayout LayOutRating(const std::vector<protocol::Question>& questions);

// The value a click at (x, y) gives question `q` laid out as `l`: a point's value, or the
// slider's at that place of its bar (clamped to its range); false when it hits neither.
bool ValueAt(const protocol::Scale& q, const RatingQuestionLayout& l, double x, double y,
             double* value);

// The answer of one rating screen: one rating per question, in order, with its value and
// its times from the screen's first swap (s: the first change, the submit); `escaped`
// when Escape ended it (the window closed) and `ratings` is empty.
struct WindowRating {
  std::vector<store::RatingRecord> ratings;
  bool escaped = false;
};

// Shows the screen of `questions` on `display` until Submit or Escape (see the top).
WindowRating AskRating(Display& display, Pacer& pacer, const TextRenderer& text,
                       const double background[3],
                       const std::vector<protocol::Question>& questions);

}  // namespace facestudy::present
