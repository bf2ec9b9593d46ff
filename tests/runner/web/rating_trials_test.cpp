// Rating trials (kind "acr", ITU-T P.910) as the server takes them: one clip a trial, no
// sides, each question answered on its scale; the ratings stored with their times, plays
// and share watched, exported as ratings.csv and read back as the ratings analysis's table.
#include <gtest/gtest.h>

#include <fstream>

#include "runner/export/analysis_tables.h"
#include "runner/export/study_export.h"
#include "runner/protocol/rating_reader.h"
#include "runner/store/study_store.h"
#include "tests/runner/web/web_study_fixture.h"

namespace facestudy::web {
namespace {

class RatingTrialsTest : public WebStudyTest {
 public:
  void SetUp() override {
    WebStudyTest::SetUp();
    p_.design.given = true, p_.design.kind = "acr";
    protocol::Question slider{"realism", "How real does the face look?", 0,
                              protocol::SliderScale()};
    p_.design.questions = {protocol::DefaultRatingQuestion(p_.design), slider};
    p_.pairs.clear();
    for (const char* e : {"Happy", "Sad"})
      for (const char* c : {"A", "B"})
        p_.pairs.push_back({e, std::string(e) + "_" + c + ".mp4", "", c, ""});
    p_.condition_pairs = {{"A", ""}, {"B", ""}};
  }
  static json Rated(long long session, const json& t, double acr, double slider) {
    return {{"session", session},
            {"trial", t["trial"]},
            {"expression", t["expression"]},
            {"a_left", t["a_left"]},
            {"ratings",
             {{{"value", acr}, {"first_move_s", 0.4}, {"submit_s", 1.5}},
              {{"value", slider}, {"submit_s", 1.5}}}},
            {"plays", 2},
            {"watched", 1.0},
            {"refreshes_shown", 120},
            {"refreshes_dropped", 0},
            {"interval_ms_max", 17.0},
            {"work_ms_median", 0.3},
            {"focus_lost", 0}};
  }
};

TEST_F(RatingTrialsTest, EachClipIsRatedOnItsScalesAndTheRatingsAreKept) {
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"R1"})"));
  ASSERT_EQ(a["plan"].size(), 8u);  // 2 items x 2 conditions x 2 blocks
  for (const json& t : a["plan"]) {
    EXPECT_TRUE(t["a_left"]);
    EXPECT_FALSE(t.contains("right"));  // ACR: one clip
  }
  const json q = a["protocol"]["design"]["questions"];
  EXPECT_EQ(q[0]["scale"]["labels"][4], "Excellent");
  EXPECT_EQ(q[1]["scale"]["kind"], "slider");
  const long long s =
      json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  json r = a;
  int n = 0;
  while (r["next"].get<size_t>() <= r["plan"].size()) {
    const json& t = r["plan"][r["next"].get<size_t>() - 1];
    r = json::parse(w.Trial(a["token"], Rated(s, t, 1 + n % 5, 10.5 * n).dump()));
    ++n;
  }
  const json& t1 = a["plan"][0];
  EXPECT_EQ(Status([&] { w.Trial(a["token"], Rated(s, t1, 6, 50).dump()); }), 409);  // answered
  const store::StudyStore st(dir_ / "study", store::Access::kRead);
  const auto trials = st.Trials();
  ASSERT_EQ(trials.size(), 8u);
  ASSERT_EQ(trials[2].ratings.size(), 2u);
  EXPECT_EQ(trials[2].ratings[0].question, "quality");
  EXPECT_EQ(trials[2].ratings[0].value, 3);
  EXPECT_DOUBLE_EQ(trials[2].ratings[1].value, 21);
  EXPECT_DOUBLE_EQ(trials[2].ratings[0].first_move_s, 0.4);
  EXPECT_TRUE(std::isnan(trials[2].ratings[1].first_move_s));
  EXPECT_EQ(trials[2].plays, 2);
  EXPECT_EQ(trials[2].watched, 1.0);
  const study::RatingsTable table = exporting::RatingsTableOf(dir_ / "study");
  EXPECT_EQ(table.ratings.size(), 16u);
  EXPECT_EQ(table.questions, (std::vector<std::string>{"quality", "realism"}));
  exporting::ExportStudy(st, dir_ / "export");
  std::ifstream csv(dir_ / "export" / exporting::kDerivativesFolder / "ratings.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "participant,item,condition,question,rating,first_move_s,submit_s,plays,watched,block,"
            "trial,position");
}

TEST_F(RatingTrialsTest, ARatingOffItsScaleOrMissingIsRefused) {
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"R2"})"));
  const long long s =
      json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  const json& t = a["plan"][0];
  EXPECT_EQ(Status([&] { w.Trial(a["token"], Rated(s, t, 6, 50).dump()); }), 409);  // ACR has 1..5
  EXPECT_EQ(Status([&] { w.Trial(a["token"], Rated(s, t, 2.5, 50).dump()); }),
            409);                                                                    // whole points
  EXPECT_EQ(Status([&] { w.Trial(a["token"], Rated(s, t, 3, 101).dump()); }), 409);  // slider 0-100
  json one = Rated(s, t, 3, 50);
  one["ratings"].erase(1);
  EXPECT_EQ(Status([&] { w.Trial(a["token"], one.dump()); }), 400);
  json choice = Rated(s, t, 3, 50);
  choice["response"] = "left";
  EXPECT_EQ(Status([&] { w.Trial(a["token"], choice.dump()); }),
            400);  // no choice in a rating trial
  EXPECT_EQ(Status([&] { w.Trial(a["token"], Rated(s, t, 3, 50).dump()); }), 200);
}

TEST_F(RatingTrialsTest, TheRatedClipsSoundOffsetIsStoredAndRefusedWithoutSound) {
  {
    WebStudy silent(p_, dir_ / "silent", urls_);
    const json a = json::parse(silent.Join(R"({"participant":"R3"})"));
    const long long s =
        json::parse(silent.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
    json body = Rated(s, a["plan"][0], 3, 50);
    body["audio_offset_ms"] = 1.5;
    EXPECT_EQ(Status([&] { silent.Trial(a["token"], body.dump()); }), 400);  // no [audio]
  }
  p_.audio.given = true, p_.audio.play = protocol::SoundClip::kLeft;  // play = "rated"
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"R4"})"));
  EXPECT_EQ(a["protocol"]["audio"]["play"], "left");  // the page plays the plan's `left`
  const long long s =
      json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  json body = Rated(s, a["plan"][0], 3, 50);
  body["audio_offset_ms"] = -2.25;
  w.Trial(a["token"], body.dump());
  const store::StudyStore st(dir_ / "study", store::Access::kRead);
  ASSERT_EQ(st.Trials().size(), 1u);
  EXPECT_DOUBLE_EQ(st.Trials()[0].timing.audio_offset_ms, -2.25);
  EXPECT_EQ(st.Trials()[0].ratings.size(), 2u);
}

}  // namespace
}  // namespace facestudy::web
