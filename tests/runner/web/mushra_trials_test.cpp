// MUSHRA trials (kind "mushra", ITU-R BS.1534 for video) as the server takes them: one
// trial an item, the labelled reference and the hidden clips (conditions, the hidden
// reference, the anchor) in an order drawn per participant and trial; a rating per clip,
// stored with the condition of the clip shown at its place, its plays and share watched.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "runner/export/analysis_tables.h"
#include "runner/protocol/rating_reader.h"
#include "runner/schedule/schedule.h"
#include "runner/store/study_store.h"
#include "tests/runner/web/web_study_fixture.h"

namespace facestudy::web {
namespace {

class MushraTrialsTest : public WebStudyTest {
 public:
  void SetUp() override {
    WebStudyTest::SetUp();
    p_.design.given = true, p_.design.kind = "mushra", p_.design.reference = "A";
    p_.design.anchors = {"quarter_resolution"};
    p_.design.questions = {protocol::DefaultRatingQuestion(p_.design)};
    p_.pairs.clear();
    for (const std::string e : {"Happy", "Sad"}) {
      protocol::Pair pair{e, e + "_A.mp4", "", "A", "A", ""};
      const std::string anchor = protocol::AnchorMoviePath(e, "A", "quarter_resolution");
      pair.hidden = {
          {"B", e + "_B.mp4"}, {"A", e + "_A.mp4"}, {"anchor_quarter_resolution", anchor}};
      urls_[anchor] = "/movies/" + e + "_anchor.mp4";
      p_.pairs.push_back(pair);
    }
    p_.condition_pairs = {{"B", "A"}};
  }
  // The trial's body: value v + 10 * position for each clip (positions 1..3), each watched
  // `watched`.
  static json Rated(long long session, const json& t, double v, double watched = 1.0) {
    json ratings = json::array();
    for (int k = 1; k <= 3; ++k)
      ratings.push_back({{"value", v + 10 * k},
                         {"first_move_s", 0.5},
                         {"submit_s", 9.0},
                         {"plays", 2},
                         {"watched", watched}});
    return {{"session", session},      {"trial", t["trial"]},    {"expression", t["expression"]},
            {"a_left", t["a_left"]},   {"ratings", ratings},     {"plays", 2},
            {"watched", watched},      {"refreshes_shown", 600}, {"refreshes_dropped", 0},
            {"interval_ms_max", 17.0}, {"work_ms_median", 0.3},  {"focus_lost", 0}};
  }
};

TEST_F(MushraTrialsTest, HiddenOrdersArePermutationsThatDifferBetweenParticipantsAndTrials) {
  std::set<std::vector<int>> seen;
  for (const std::string id : {"P1", "P2", "P3"})
    for (int trial = 1; trial <= 4; ++trial) {
      std::vector<int> order = schedule::HiddenOrder(3, id, trial, 6);
      EXPECT_EQ(order, schedule::HiddenOrder(3, id, trial, 6));  // the server and the page agree
      seen.insert(order);
      std::sort(order.begin(), order.end());
      EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 5}));
    }
  EXPECT_GT(seen.size(), 6u);  // of 12 draws of 720 orders
  EXPECT_THROW(schedule::HiddenOrder(3, "P1", 1, 0), std::invalid_argument);
}

TEST_F(MushraTrialsTest, EachClipIsStoredWithTheConditionShownAtItsPlace) {
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"M1"})"));
  ASSERT_EQ(a["plan"].size(), 4u);  // 2 items x 2 blocks
  const long long s =
      json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  json r = a;
  while (r["next"].get<size_t>() <= r["plan"].size()) {
    const json& t = r["plan"][r["next"].get<size_t>() - 1];
    r = json::parse(w.Trial(a["token"], Rated(s, t, 1).dump()));
  }
  const store::StudyStore st(dir_ / "study", store::Access::kRead);
  const auto trials = st.Trials();
  ASSERT_EQ(trials.size(), 4u);
  for (size_t i = 0; i < trials.size(); ++i) {
    const json& planned = a["plan"][i];
    const std::string e = planned["expression"];
    EXPECT_EQ(planned["reference"], "/movies/" + e + "A.mp4");
    const std::map<std::string, std::string> url_of{
        {"B", "/movies/" + e + "B.mp4"},
        {"A", "/movies/" + e + "A.mp4"},
        {"anchor_quarter_resolution", "/movies/" + e + "_anchor.mp4"}};
    ASSERT_EQ(trials[i].ratings.size(), 3u);
    for (const store::RatingRecord& x : trials[i].ratings) {
      const std::string blind = planned["clips"][static_cast<size_t>(x.position - 1)];
      EXPECT_EQ(blind.rfind("/movies/b/", 0), 0u) << blind;  // no name, no number of the movie
      EXPECT_NE(blind, planned["reference"]);                // the hidden reference too
      EXPECT_EQ(w.MovieOfBlindUrl(blind), url_of.at(x.condition));
      EXPECT_DOUBLE_EQ(x.value, 1 + 10 * x.position);
      EXPECT_EQ(x.plays, 2);
      EXPECT_DOUBLE_EQ(x.watched, 1.0);
    }
  }
}

TEST_F(MushraTrialsTest, EachParticipantsClipsHaveBlindUrlsOfTheirOwn) {
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"B1"})"));
  const json b = json::parse(w.Join(R"({"participant":"B2"})"));
  std::set<std::string> seen;
  for (const json* plan : {&a["plan"], &b["plan"]})
    for (const json& t : *plan)
      for (const json& c : t["clips"]) EXPECT_TRUE(seen.insert(c.get<std::string>()).second);
  EXPECT_EQ(seen.size(), 2u * 4 * 3);  // 2 participants x 4 trials x 3 clips
  EXPECT_EQ(w.MovieOfBlindUrl("/movies/b/000000000000000000000000.mp4"), "");
  EXPECT_EQ(w.MovieOfBlindUrl("/movies/0.mp4"), "");
}

TEST_F(MushraTrialsTest, TheRatingsTableNamesTheDesignsReferenceFirst) {
  p_.analysis.exclusions = {{study::kMushraRule, 0.3, 7}, {"median_rt_below", 0.2, 8}};
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"M3"})"));
  const long long s =
      json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  w.Trial(a["token"], Rated(s, a["plan"][0], 1).dump());
  const study::RatingsTable t = exporting::RatingsTableOf(dir_ / "study");
  EXPECT_EQ(t.reference, "A");
  ASSERT_EQ(t.conditions.size(), 3u);
  EXPECT_EQ(t.conditions.front(), "A");  // the model's base, whatever the order shown
  EXPECT_EQ(t.ratings.size(), 3u);
  ASSERT_EQ(t.rules.size(), 1u);  // the study's screening rule, with its bound
  EXPECT_EQ(t.rules[0].name, study::kMushraRule);
  EXPECT_DOUBLE_EQ(t.rules[0].bound, 0.3);
}

TEST_F(MushraTrialsTest, AClipRatedBeforeItPlayedThroughOrAMissingClipIsRefused) {
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"M2"})"));
  const long long s =
      json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  const json& t = a["plan"][0];
  EXPECT_EQ(Status([&] { w.Trial(a["token"], Rated(s, t, 1, 0.5).dump()); }), 400);
  json two = Rated(s, t, 1);
  two["ratings"].erase(2);
  EXPECT_EQ(Status([&] { w.Trial(a["token"], two.dump()); }), 400);
  EXPECT_EQ(Status([&] { w.Trial(a["token"], Rated(s, t, 75).dump()); }), 409);  // 105: off 0-100
  EXPECT_EQ(Status([&] { w.Trial(a["token"], Rated(s, t, 1).dump()); }), 200);
}

}  // namespace
}  // namespace facestudy::web
