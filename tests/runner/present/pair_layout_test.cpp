// Where a trial's clips go on screen, without a window: the arrangement of a pair and of
// an XAB trial's three clips against the table of cases the page's trialLayout passes too
// (tests/cases/trial_layout_cases.json, read by tests/web/page_logic_test.mjs), the pair's
// width from visual angle, and whole even pixels that fit the window.
#include "runner/present/pair_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace facestudy::present {
namespace {

using nlohmann::json;

// The cases of tests/cases/trial_layout_cases.json.
json LayoutCases() {
  std::ifstream in(std::filesystem::path(FACESTUDY_SOURCE_DIR) / "tests" / "cases" /
                   "trial_layout_cases.json");
  return json::parse(in).at("cases");
}

// A part of a TrialLayout as the table writes it: {x, y, w, h}, or null where w == 0.
json PartJson(const Rect& r) {
  if (r.w == 0) return nullptr;
  return {{"x", r.x}, {"y", r.y}, {"w", r.w}, {"h", r.h}};
}

// The arrangement a protocol with the case's [design] gets (null: the default design).
Arrangement ArrangementOf(const json& design) {
  protocol::Protocol p;
  if (!design.is_null()) {
    p.design.kind = design.at("kind").get<std::string>();
    p.design.layout = design.at("layout").get<std::string>();
    p.design.question = design.at("question").get<std::string>();
  }
  return Arrangement::Of(p);
}

TEST(PairLayout, EveryTrialIsLaidOutAsTheTableOfCasesSays) {
  const json cases = LayoutCases();
  ASSERT_GE(cases.size(), 10u);
  for (const json& c : cases) {
    const TrialLayout l =
        ArrangeClips(ArrangementOf(c.at("design")), c.at("w").get<int>(), c.at("h").get<int>());
    const json got = {{"width", l.width},
                      {"height", l.height},
                      {"left", PartJson(l.left)},
                      {"right", PartJson(l.right)},
                      {"reference", PartJson(l.reference)},
                      {"question", PartJson(l.question)},
                      {"label", PartJson(l.label)}};
    EXPECT_EQ(got, c.at("expect")) << c.at("what").get<std::string>() << "\n got " << got.dump();
  }
}

TEST(PairLayout, VisualAngleGivesTheWidthAndWholeEvenPixels) {
  PairGeometry p;
  p.pair_width_deg = 17.0, p.viewing_distance_cm = 80.0, p.monitor_width_mm = 400.0;
  // 1280 px over 400 mm: 3.2 px/mm; 2 * 800 * tan(8.5 deg) = 239.1 mm = 765.2 px.
  const PairSize s = SizeFromVisualAngle(p, {1280, 0}, 1280, 1024, 1280, 2 * 480.0 / 640);
  EXPECT_NEAR(s.width_px, 2 * 800 * std::tan(8.5 * M_PI / 180) * 3.2, 1e-6);
  EXPECT_TRUE(s.note.empty());
  const ClipLayout l = LayOutClips(s, 480, 640, 1280, 1024);
  EXPECT_EQ(l.shown_w % 2, 0);
  EXPECT_EQ(l.shown_w, 382);  // 765.2 / 2 = 382.6, rounded to an even 382
  EXPECT_EQ(l.shown_h, 510);  // 640 * 765.2 / 960
  EXPECT_NEAR(l.shown_deg, 2 * std::atan(2.0 * 382 / 3.2 / 2 / 800) * 180 / M_PI, 1e-9);
  // No physical size anywhere: fitted, with a note saying how to set it.
  p.monitor_width_mm = 0;
  EXPECT_NE(SizeFromVisualAngle(p, {1280, 0}, 1280, 1024, 1280, 1.5).note.find("monitor_width_mm"),
            std::string::npos);
  // Too wide for the window: shrunk to fit, with a note.
  p.monitor_width_mm = 100;
  const PairSize big = SizeFromVisualAngle(p, {1280, 0}, 1280, 1024, 1280, 1.5);
  EXPECT_DOUBLE_EQ(big.width_px, 1280);
  EXPECT_NE(big.note.find("shown smaller"), std::string::npos);
}

TEST(PairLayout, AnXabArrangementFitsTheWindowAndAPairFitsAsBefore) {
  for (const Arrangement a : {Arrangement{true, false, true}, Arrangement{true, true, true},
                              Arrangement{false, false, true}}) {
    const ClipLayout l = LayOutClips({}, 480, 640, 960, 640, a);
    const TrialLayout t = ArrangeClips(a, l.shown_w, l.shown_h);
    EXPECT_LE(t.width, 960);
    EXPECT_LE(t.height, 640);
    EXPECT_GE(std::max(t.width / 960.0, t.height / 640.0), 0.97);  // fills it
    EXPECT_EQ(l.shown_w % 2, 0);
  }
  const ClipLayout pair = LayOutClips({}, 480, 640, 960, 640);
  EXPECT_EQ(pair.shown_w, 480);
  EXPECT_EQ(pair.shown_h, 640);
  // 17 degrees for the two candidates, whose arrangement above the reference does not fit
  // 1280 x 1024: shrunk, with a note.
  PairGeometry g;
  g.pair_width_deg = 17.0, g.viewing_distance_cm = 80.0, g.monitor_width_mm = 400.0;
  const Arrangement above{true, false, true};
  const PairSize s = SizeFromVisualAngle(g, {1280, 0}, 1280, 1024, 1280, 2 * 480.0 / 640, above);
  EXPECT_NE(s.note.find("shown smaller"), std::string::npos) << s.note;
  EXPECT_NEAR(s.width_px, MaxPairWidth(above, 480.0 / 640, 1280, 1024), 1e-9);
}

// Several questions show their prompts in turn in one band: it exists when any of them
// has a prompt, the first's empty or not; one question without a prompt (the paper's) has
// none, and the pair keeps the window to itself.
TEST(PairLayout, ABandForTheQuestionsWhenAnyOfThemHasAPrompt) {
  protocol::Protocol p;
  p.design.questions = {{"preference", "", 0}};
  EXPECT_FALSE(Arrangement::Of(p).question);
  EXPECT_TRUE(Arrangement::Of(p).plain_pair());
  p.design.questions = {{"natural", "", 3}, {"lipsync", "Which has better lip sync?", 6}};
  EXPECT_TRUE(Arrangement::Of(p).question);
  const TrialLayout l = ArrangeClips(Arrangement::Of(p), 480, 640);
  EXPECT_EQ(l.question.h, 640 / 8);
  EXPECT_EQ(l.left.y, 640 / 8);  // the clips below the band
  p.design.questions = {{"natural", "Which face moves more naturally?", 3},
                        {"lipsync", "Which has better lip sync?", 6}};
  p.design.question = p.design.questions.front().prompt;
  EXPECT_TRUE(Arrangement::Of(p).question);
}

}  // namespace
}  // namespace facestudy::present
