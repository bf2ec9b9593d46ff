// The lab window's rating screen against a fake display: its boxes and bar where the
// layout says, a click on a point or the bar giving that value, digits picking a point,
// Submit refused until every question has a value, the times from the screen's onset,
// Escape ending it unanswered; a rating trial's one clip centred; a click mapped into the
// text screen.
#include "runner/present/rating_window.h"

#include <gtest/gtest.h>

#include <map>

#include "runner/protocol/rating_reader.h"

namespace facestudy::present {
namespace {

using std::chrono::milliseconds;

// Swaps exactly one period apart on a clock of its own; after given swaps (counted from 0)
// it clicks at a text-screen point or presses a key.
class FakeDisplay final : public Display {
 public:
  void UploadClip(int, int, const std::vector<uint8_t>&) override {}
  void UploadText(const std::vector<uint8_t>& bgra) override { uploads += !bgra.empty(); }
  void SetClipBackground(const std::vector<uint8_t>&) override {}
  void Draw(bool, bool, int) override {}
  void Finish() override {}
  SwapTime Swap() override {
    now_ += milliseconds(10);
    ++swaps_;
    return {now_, -1};
  }
  void Poll() override {
    if (const auto c = clicks.find(swaps_ - 1); c != clicks.end())
      input_.clicks.push_back({c->second.first, c->second.second, now_ + milliseconds(1)});
    if (const auto k = keys.find(swaps_ - 1); k != keys.end())
      input_.keys.push_back({k->second, now_ + milliseconds(1)});
    if (swaps_ > 1000) input_.keys.push_back({"ESCAPE", now_});  // a test that never ends
  }
  void WaitEventsUntil(Clock::time_point) override {}
  bool Closed() const override { return false; }
  input::InputQueue& input() override { return input_; }
  int shown_width() const override { return 2; }
  int shown_height() const override { return 2; }

  std::map<int, std::pair<double, double>> clicks;
  std::map<int, std::string> keys;
  int uploads = 0;

 private:
  int swaps_ = 0;
  Clock::time_point now_ = Clock::now() - std::chrono::hours(1);
  input::InputQueue input_;
};

const std::vector<protocol::Question> kTwo = {
    {"quality", "How good is this clip?", 3, protocol::AcrScale()},
    {"realism", "How real does it look?", 8, protocol::SliderScale()}};

std::pair<double, double> Centre(const Rect& r) {
  return {r.x + r.w / 2.0, r.y + r.h / 2.0};
}

TEST(RatingLayout, PointsInARowTheBarBetweenItsLabelsAndSubmitBelowAllInsideTheScreen) {
  const RatingLayout l = LayOutRating(kTwo);
  ASSERT_EQ(l.questions.size(), 2u);
  const RatingQuestionLayout& acr = l.questions[0];
  ASSERT_EQ(acr.points.size(), 5u);
  for (size_t i = 1; i < acr.points.size(); ++i) {
    EXPECT_GT(acr.points[i].x, acr.points[i - 1].x + acr.points[i - 1].w);  // apart, in order
    EXPECT_EQ(acr.points[i].y, acr.points[0].y);
  }
  // The places tests/cli/rating_window.py clicks.
  EXPECT_EQ(acr.points[0].x, 30);
  EXPECT_EQ(acr.points[1].x, 212);
  EXPECT_EQ(acr.points[0].w, 172);
  EXPECT_EQ(acr.points[0].y, 162);
  EXPECT_EQ(acr.points[0].h, 70);
  const RatingQuestionLayout& slider = l.questions[1];
  EXPECT_TRUE(slider.points.empty());
  EXPECT_EQ(slider.bar.x, 180);
  EXPECT_EQ(slider.bar.w, 600);
  EXPECT_EQ(slider.bar.y, 352);
  EXPECT_LT(slider.low_label.x + slider.low_label.w, slider.bar.x);
  EXPECT_GT(slider.high_label.x, slider.bar.x + slider.bar.w);
  EXPECT_EQ(l.submit.x, 370);
  EXPECT_EQ(l.submit.y, 482);
  EXPECT_LE(l.submit.y + l.submit.h, kTextHeight);
  double v = 0;
  EXPECT_TRUE(ValueAt(kTwo[0].scale, acr, acr.points[3].x + 5, acr.points[3].y + 5, &v));
  EXPECT_EQ(v, 4);
  EXPECT_TRUE(ValueAt(kTwo[1].scale, slider, slider.bar.x + 150, slider.bar.y + 10, &v));
  EXPECT_DOUBLE_EQ(v, 25);
  EXPECT_FALSE(ValueAt(kTwo[0].scale, acr, 5, 5, &v));
}

TEST(AskRating, ClicksAndDigitsGiveTheValuesAndSubmitWaitsForEveryQuestion) {
  FakeDisplay d;
  Pacer pacer(d, true, 0.01);
  const TextRenderer text;
  const double bg[3] = {0.4, 0.4, 0.4};
  const RatingLayout l = LayOutRating(kTwo);
  d.clicks[2] = Centre(l.submit);  // nothing rated yet: refused
  d.keys[4] = "4";                 // the first categorical question's point 4
  d.clicks[6] = Centre(l.submit);  // the slider unset: refused
  d.clicks[8] = {l.questions[1].bar.x + 450.0, Centre(l.questions[1].bar).second};  // at 75
  d.clicks[10] = Centre(l.questions[0].points[1]);  // a change of mind: 2
  d.clicks[12] = Centre(l.submit);
  const WindowRating r = AskRating(d, pacer, text, bg, kTwo);
  ASSERT_FALSE(r.escaped);
  ASSERT_EQ(r.ratings.size(), 2u);
  EXPECT_EQ(r.ratings[0].question, "quality");
  EXPECT_EQ(r.ratings[0].value, 2);
  EXPECT_DOUBLE_EQ(r.ratings[1].value, 75);
  // Times from the first swap (10 ms a swap, each event 1 ms after its swap).
  EXPECT_NEAR(r.ratings[0].first_move_s, 0.041, 1e-9);
  EXPECT_NEAR(r.ratings[1].first_move_s, 0.081, 1e-9);
  EXPECT_NEAR(r.ratings[0].submit_s, 0.121, 1e-9);
  EXPECT_EQ(r.ratings[1].submit_s, r.ratings[0].submit_s);
  EXPECT_GE(d.uploads, 4);  // redrawn at each change
}

TEST(AskRating, EscapeEndsTheScreenUnanswered) {
  FakeDisplay d;
  Pacer pacer(d, true, 0.01);
  const TextRenderer text;
  const double bg[3] = {0.4, 0.4, 0.4};
  d.keys[3] = "ESCAPE";
  const WindowRating r = AskRating(d, pacer, text, bg, {kTwo[0]});
  EXPECT_TRUE(r.escaped);
  EXPECT_TRUE(r.ratings.empty());
}

TEST(RatingTrialLayout, TheOneClipIsCentredAndAClickMapsIntoTheTextScreen) {
  const TrialLayout one = ArrangeClips({false, false, false, true}, 320, 240);
  EXPECT_EQ(one.width, 320);
  EXPECT_EQ(one.left.w, 320);
  EXPECT_EQ(one.right.w, 0);
  double x = 0, y = 0;
  TextPoint(1920, 1080, 960, 540, &x, &y);  // the centre of a full-HD screen
  EXPECT_DOUBLE_EQ(x, kTextWidth / 2.0);
  EXPECT_DOUBLE_EQ(y, kTextHeight / 2.0);
  TextPoint(kTextWidth, kTextHeight, 12, 34, &x, &y);  // the windowed screen: the same pixels
  EXPECT_DOUBLE_EQ(x, 12);
  EXPECT_DOUBLE_EQ(y, 34);
}

}  // namespace
}  // namespace facestudy::present
