// Several questions per trial online (runner/web/web_study.cpp): the page is told the
// design's questions in order, and POST /api/trial takes one answer per question (the
// first as response/rt_s, the others in `further`), refuses another count or a bad entry
// with 400 before anything is stored, and stores every answer under its question's id
// with chose_a from the trial's side.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "runner/store/study_store.h"
#include "runner/web/web_study.h"
#include "tests/temp_dir.h"

namespace facestudy::web {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

class WebStudyQuestionsTest : public test::TempDir {
 protected:
  void SetUp() override {
    TempDir::SetUp();
    fs::create_directories(dir_ / "stimuli");
    p_.file = dir_ / "p.toml";
    p_.name = "questions";
    p_.stimuli = dir_ / "stimuli";
    p_.blocks = 2;
    p_.seed = 5;
    p_.design.given = true;
    p_.design.questions = {{"lipsync", "Which has better lip sync?", 3},
                           {"realism", "Which is more realistic?", 6}};
    p_.design.question = p_.design.questions.front().prompt;
    for (const std::string e : {"Talk", "Sing"}) {
      p_.pairs.push_back({e, e + "_ours.mp4", e + "_base.mp4", "ours", "baseline"});
      urls_[e + "_ours.mp4"] = "/movies/" + e + "ours.mp4";
      urls_[e + "_base.mp4"] = "/movies/" + e + "base.mp4";
    }
  }
  static int Status(const std::function<void()>& f) {
    try {
      f();
    } catch (const WebError& e) {
      return e.status;
    }
    return 200;
  }
  // A trial body answering planned trial `t`: the first question on the left after 0.8 s,
  // then `further` as given.
  static json Answer(long long session, const json& t, const json& further) {
    json j = {{"session", session},    {"trial", t["trial"]},    {"expression", t["expression"]},
              {"a_left", t["a_left"]}, {"response", "left"},     {"rt_s", 0.8},
              {"refreshes_shown", 50}, {"refreshes_dropped", 0}, {"interval_ms_max", 17.0},
              {"work_ms_median", 0.3}, {"focus_lost", 0}};
    if (!further.is_null()) j["further"] = further;
    return j;
  }
  protocol::Protocol p_;
  std::map<std::string, std::string> urls_;
};

TEST_F(WebStudyQuestionsTest, ThePageIsToldEveryQuestionInOrder) {
  WebStudy w(p_, dir_ / "study", urls_);
  const json design = json::parse(w.Join(R"({"participant":"Q1"})"))["protocol"]["design"];
  EXPECT_EQ(design["question"], "Which has better lip sync?");  // the first, as before
  EXPECT_EQ(design["questions"], json::parse(R"([
      {"id": "lipsync", "prompt": "Which has better lip sync?"},
      {"id": "realism", "prompt": "Which is more realistic?"}])"));
}

// A design that declares no question (the paper's) has one, with no prompt.
TEST_F(WebStudyQuestionsTest, ADesignOfOneQuestionSendsItAndTakesAnAnswerWithoutFurther) {
  p_.design = {};
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"Q2"})"));
  EXPECT_EQ(a["protocol"]["design"]["questions"],
            json::parse(R"([{"id": "preference", "prompt": ""}])"));
  const long long s =
      json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  EXPECT_EQ(Status([&] { w.Trial(a["token"], Answer(s, a["plan"][0], nullptr).dump()); }), 200);
  EXPECT_EQ(Status([&] { w.Trial(a["token"], Answer(s, a["plan"][1], json::array()).dump()); }),
            200);
  const json extra = json::parse(R"([{"response": "left", "rt_s": 0.5}])");
  EXPECT_EQ(Status([&] { w.Trial(a["token"], Answer(s, a["plan"][2], extra).dump()); }), 400);
  EXPECT_EQ(w.trials_recorded(), 2);
}

TEST_F(WebStudyQuestionsTest, AGoodAnswerStoresEveryQuestionUnderItsId) {
  json plan;
  {
    WebStudy w(p_, dir_ / "study", urls_);
    const json a = json::parse(w.Join(R"({"participant":"Q3"})"));
    plan = a["plan"];
    const long long s =
        json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
    // Trial 1: realism answered on the right; trial 2 on the left.
    for (int i = 0; i < 2; ++i) {
      const json further = {{{"response", i == 0 ? "right" : "left"}, {"rt_s", 1.25}}};
      const json r = json::parse(w.Trial(a["token"], Answer(s, plan[i], further).dump()));
      EXPECT_FALSE(r["duplicate"]);
    }
    EXPECT_EQ(w.trials_recorded(), 2);
  }
  const store::StudyStore read(dir_ / "study", store::Access::kRead);
  const std::vector<store::TrialRecord> trials = read.Trials();
  ASSERT_EQ(trials.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const store::TrialRecord& t = trials[i];
    const bool a_left = plan[i]["a_left"].get<bool>();
    EXPECT_EQ(t.trial, i + 1);
    EXPECT_TRUE(t.response_left);  // the first question, as before
    EXPECT_EQ(t.chose_a, a_left ? 1 : 0);
    EXPECT_DOUBLE_EQ(t.rt_s, 0.8);
    ASSERT_EQ(t.further.size(), 1u);
    EXPECT_EQ(t.further[0].question, "realism");
    EXPECT_EQ(t.further[0].response_left, i == 1);
    // ours (the pair's first condition) chosen when the side chosen is the side it is on.
    EXPECT_EQ(t.further[0].chose_a, (i == 1) == a_left ? 1 : 0);
    EXPECT_DOUBLE_EQ(t.further[0].rt_s, 1.25);
  }
}

TEST_F(WebStudyQuestionsTest, AMissingExtraOrBadFurtherAnswerIsRefusedAndNothingStored) {
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"Q4"})"));
  const long long s =
      json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  const json& t = a["plan"][0];
  const auto status = [&](const json& further) {
    return Status([&] { w.Trial(a["token"], Answer(s, t, further).dump()); });
  };
  const json one = {{"response", "right"}, {"rt_s", 0.5}};
  EXPECT_EQ(status(nullptr), 400);                  // no further answer
  EXPECT_EQ(status(json::array()), 400);            // none
  EXPECT_EQ(status(json::array({one, one})), 400);  // one too many
  EXPECT_EQ(status(json::array({one, one, one, one, one, one, one, one, one})), 400);  // > 8
  EXPECT_EQ(status(json::array({{{"response", "up"}, {"rt_s", 0.5}}})), 400);
  EXPECT_EQ(status(json::array({{{"response", true}, {"rt_s", 0.5}}})), 400);
  EXPECT_EQ(status(json::array({{{"response", "left"}, {"rt_s", -0.1}}})), 400);
  EXPECT_EQ(status(json::array({{{"response", "left"}, {"rt_s", 3601}}})), 400);
  EXPECT_EQ(status(json::array({{{"response", "left"}, {"rt_s", "1"}}})), 400);
  EXPECT_EQ(status(json::array({{{"response", "left"}}})), 400);  // no rt_s
  EXPECT_EQ(status(json::array({{{"response", "left"}, {"rt_s", 1}, {"id", "realism"}}})), 400);
  EXPECT_EQ(status(json::array({"left"})), 400);
  EXPECT_EQ(status(json{{"response", "left"}, {"rt_s", 1}}), 400);  // an object, not an array
  EXPECT_EQ(w.trials_recorded(), 0);
  try {
    w.Trial(a["token"], Answer(s, t, json::array({{{"response", "up"}, {"rt_s", 0.5}}})).dump());
    FAIL();
  } catch (const WebError& e) {
    EXPECT_EQ(std::string(e.what()),
              "field 'further', entry 1: field 'response' must be \"left\" or \"right\"");
  }
  try {
    w.Trial(a["token"], Answer(s, t, json::array()).dump());
    FAIL();
  } catch (const WebError& e) {
    EXPECT_EQ(std::string(e.what()),
              "field 'further' must hold one answer per question after the first, 1 (it holds 0)");
  }
  EXPECT_EQ(status(json::array({one})), 200);  // the same trial, answered whole
  EXPECT_EQ(w.trials_recorded(), 1);
}

}  // namespace
}  // namespace facestudy::web
