// A trial's further questions against a fake display: each prompt in turn and the first
// again at the end, one run per question with its own onset, Escape stopping them, the
// simulated participant asked per question, and what the store gets of the answers.
#include "runner/present/further_questions.h"

#include <gtest/gtest.h>

#include <map>

namespace facestudy::present {
namespace {

using std::chrono::milliseconds;

// Swaps exactly one period apart on a clock of its own (an hour in the past), and presses
// keys just after given swaps, counted over the display's life (0: its first swap).
class FakeDisplay final : public Display {
 public:
  explicit FakeDisplay(double period_s) : period_(period_s) {}
  void UploadClip(int, int, const std::vector<uint8_t>&) override {}
  void UploadText(const std::vector<uint8_t>&) override {}
  void SetClipBackground(const std::vector<uint8_t>&) override {}
  void Draw(bool, bool clear, int) override { clears += clear; }
  void Finish() override {}
  SwapTime Swap() override {
    now_ += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_));
    times.push_back(now_);
    return {now_, -1};
  }
  void Poll() override {
    const int n = static_cast<int>(times.size()) - 1;
    if (presses.count(n)) input_.keys.push_back({presses[n], now_ + milliseconds(1)});
  }
  void WaitEventsUntil(Clock::time_point) override {}
  bool Closed() const override { return false; }
  input::InputQueue& input() override { return input_; }
  int shown_width() const override { return 2; }
  int shown_height() const override { return 2; }

  std::map<int, std::string> presses;  // swap -> key pressed just after it
  std::vector<Clock::time_point> times;
  int clears = 0;

 private:
  double period_;
  Clock::time_point now_ = Clock::now() - std::chrono::hours(1);
  input::InputQueue input_;
};

class Still final : public FrameSource {
 public:
  const std::vector<uint8_t>& Pop() override { return frame_; }

 private:
  std::vector<uint8_t> frame_ = std::vector<uint8_t>(16, 0);
};

const std::vector<protocol::Question> kQuestions = {
    {"natural", "Which face moves more naturally?", 3},
    {"lipsync", "Which has better lip sync?", 6},
    {"realism", "Which is more realistic?", 9}};

struct Fixture {
  FakeDisplay display{1.0 / 60};
  Pacer pacer{display, true, 1.0 / 60};
  Still left, right;
  std::vector<std::string> shown;  // the band's prompts, in order
  TrialPlayback playback;
  Fixture() { playback.response_keys = {"LEFT", "RIGHT"}; }
  FurtherAnswers Ask(const std::vector<protocol::Question>& q, const Autopilot& pilot = {},
                     bool a_left = true) {
    return AskFurtherQuestions(
        display, pacer, {&left, &right}, playback, q,
        [this](const std::string& p) { shown.push_back(p); }, pilot, a_left);
  }
};

TEST(FurtherQuestions, EachIsAskedInTurnWithItsOwnOnsetAndTheFirstPromptComesBack) {
  Fixture f;
  f.playback.kept_back_buffer = true;
  f.display.presses = {{3, "LEFT"}, {8, "RIGHT"}};
  const FurtherAnswers a = f.Ask(kQuestions);
  EXPECT_FALSE(a.escaped);
  ASSERT_EQ(a.runs.size(), 2u);
  EXPECT_EQ(a.left, (std::vector<bool>{true, false}));
  EXPECT_EQ(f.shown, (std::vector<std::string>{kQuestions[1].prompt, kQuestions[2].prompt,
                                               kQuestions[0].prompt}));
  // The second question's onset is its own first refresh, after the first's key.
  EXPECT_EQ(a.runs[0].onset.time, f.display.times[0]);
  EXPECT_EQ(a.runs[1].onset.time, f.display.times[4]);
  EXPECT_EQ(a.runs[0].refreshes, 4);
  EXPECT_EQ(a.runs[1].refreshes, 5);
  // With a kept back buffer only a question's first refresh is drawn whole: its prompt.
  EXPECT_EQ(f.display.clears, 2);
  const std::vector<store::QuestionResponse> r = FurtherResponses(kQuestions, a, true);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].question, "lipsync");
  EXPECT_TRUE(r[0].response_left);
  EXPECT_EQ(r[0].chose_a, 1);  // A on the left, left chosen
  EXPECT_NEAR(r[0].rt_s, 3.0 / 60 + 0.001, 1e-6);
  EXPECT_EQ(r[1].question, "realism");
  EXPECT_FALSE(r[1].response_left);
  EXPECT_EQ(r[1].chose_a, 0);
  EXPECT_NEAR(r[1].rt_s, 4.0 / 60 + 0.001, 1e-6);
  // A on the right: the same sides are the other condition.
  const std::vector<store::QuestionResponse> b = FurtherResponses(kQuestions, a, false);
  EXPECT_EQ(b[0].chose_a, 0);
  EXPECT_EQ(b[1].chose_a, 1);
}

TEST(FurtherQuestions, EscapeStopsThemAndLeavesNothingToStore) {
  Fixture f;
  f.display.presses = {{2, "ESCAPE"}, {5, "LEFT"}};
  const FurtherAnswers a = f.Ask(kQuestions);
  EXPECT_TRUE(a.escaped);
  EXPECT_EQ(a.runs.size(), 1u);  // the third question was never asked
  EXPECT_TRUE(a.left.empty());
  EXPECT_EQ(f.shown, (std::vector<std::string>{kQuestions[1].prompt, kQuestions[0].prompt}));
  EXPECT_TRUE(FurtherResponses(kQuestions, a, true).empty());
}

TEST(FurtherQuestions, OneQuestionAsksNothingMore) {
  Fixture f;
  const FurtherAnswers a = f.Ask({kQuestions[0]});
  EXPECT_TRUE(a.runs.empty());
  EXPECT_FALSE(a.escaped);
  EXPECT_TRUE(f.shown.empty());
  EXPECT_TRUE(f.display.times.empty());  // no refresh drawn
}

TEST(FurtherQuestions, TheSimulatedParticipantIsAskedEachQuestionById) {
  Fixture f;
  std::vector<std::string> asked;
  const Autopilot pilot = [&](ScreenKind kind, bool a_left, const std::string& item) {
    EXPECT_EQ(kind, ScreenKind::kFurtherQuestion);
    EXPECT_FALSE(a_left);
    asked.push_back(item);
    return AutopilotKey{item == "lipsync" ? "RIGHT" : "LEFT", 0.0};
  };
  const FurtherAnswers a = f.Ask(kQuestions, pilot, /*a_left=*/false);
  EXPECT_EQ(asked, (std::vector<std::string>{"lipsync", "realism"}));
  EXPECT_EQ(a.left, (std::vector<bool>{false, true}));
  const std::vector<store::QuestionResponse> r = FurtherResponses(kQuestions, a, false);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].chose_a, 1);  // A on the right, right chosen
  EXPECT_EQ(r[1].chose_a, 0);
}

TEST(FurtherQuestions, TheWholeTrialSumsItsDropsAndKeepsTheFirstAnswersTiming) {
  TrialRun first, second, third;
  first.key = {"LEFT", Clock::now()}, first.refreshes = 40, first.dropped = 1;
  first.interval_max_s = 0.02, first.work_ms = {1, 2}, first.new_frame_ms = {2};
  second.dropped = 2, second.interval_max_s = 0.05, second.work_ms = {3}, second.new_frame_ms = {3};
  third.dropped = 0, third.interval_max_s = 0.01, third.work_ms = {4, 5};
  const TrialRun whole = WholeTrial(first, {second, third});
  EXPECT_EQ(whole.dropped, 3);
  EXPECT_EQ(whole.refreshes, 40);  // to the first answer
  EXPECT_EQ(whole.key.key, "LEFT");
  EXPECT_DOUBLE_EQ(whole.interval_max_s, 0.05);
  EXPECT_EQ(whole.work_ms, (std::vector<double>{1, 2, 3, 4, 5}));
  EXPECT_EQ(whole.new_frame_ms, (std::vector<double>{2, 3}));
  EXPECT_EQ(WholeTrial(first, {}).dropped, 1);
}

}  // namespace
}  // namespace facestudy::present
