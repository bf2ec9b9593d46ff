// The online study without a browser: HMAC known answers, pseudonyms and tokens, schema
// checks of every request, idempotent trials, token scope, repeats; then the HTTP server
// itself (cpp-httplib client against a server on a free port): the allowlist, headers,
// size limits and rate limits.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "facestudy/common/input_error.h"
#include "media/h264_writer.h"
#include "runner/schedule/schedule.h"
#include "runner/web/crypto.h"
#include "runner/web/web_server.h"
#include "runner/web/web_study.h"
#include "tests/runner/web/web_study_fixture.h"
#include "tests/temp_dir.h"

namespace facestudy::web {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

TEST(Crypto, HmacSha256MatchesRfc4231Case2) {
  EXPECT_EQ(HmacSha256Hex("Jefe", "what do ya want for nothing?"),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
}

TEST(Crypto, RandomHexIsFreshAndSameSecretComparesWhole) {
  EXPECT_EQ(RandomHex(32).size(), 64u);
  EXPECT_NE(RandomHex(16), RandomHex(16));
  EXPECT_TRUE(SameSecret("abc", "abc"));
  EXPECT_FALSE(SameSecret("abc", "abd"));
  EXPECT_FALSE(SameSecret("abc", "abcd"));
}

// WebStudyTest: web_study_fixture.h.

// The page gets each item as declared: a scale's points with what the screen shows of
// them, a number's range and unit.
TEST_F(WebStudyTest, TheQuestionnaireGoesToThePageAsDeclared) {
  p_.questionnaire[0].minimum = 18, p_.questionnaire[0].maximum = 99;
  p_.questionnaire[0].unit = "years";
  protocol::QuestionnaireItem familiarity;
  familiarity.id = "familiarity", familiarity.type = "scale";
  familiarity.minimum = 0, familiarity.maximum = 2, familiarity.labels = {"none", "expert"};
  p_.questionnaire.push_back(familiarity);
  WebStudy w(p_, dir_ / "study", urls_);
  const json q = json::parse(w.Join(R"({"participant":"P01"})"))["protocol"]["questionnaire"];
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q[0]["type"], "number");
  EXPECT_EQ(q[0]["minimum"], 18);
  EXPECT_EQ(q[0]["maximum"], 99);
  EXPECT_EQ(q[0]["unit"], "years");
  EXPECT_EQ(q[0]["range"], "18 to 99 years");
  EXPECT_EQ(q[1]["options"], json({"left", "right"}));
  EXPECT_FALSE(q[1].contains("minimum"));
  EXPECT_EQ(q[2]["choices"], json::parse(R"([{"value": "0", "text": "0 - none"},
      {"value": "1", "text": "1"}, {"value": "2", "text": "2 - expert"}])"));
}

TEST_F(WebStudyTest, JoinGivesThePseudonymsScheduleAndAStableToken) {
  WebStudy w(p_, dir_ / "study", urls_);
  const json j = json::parse(w.Join(R"({"participant":"P01"})"));
  const std::string id = j["participant"];
  EXPECT_EQ(id, w.Pseudonym("P01"));
  EXPECT_EQ(id.size(), 21u);
  EXPECT_EQ(w.Participant(j["token"]), id);
  const auto plan = schedule::MakeSchedule(p_, id);  // as `run --participant <id>` plans
  ASSERT_EQ(j["plan"].size(), plan.size());
  for (size_t i = 0; i < plan.size(); ++i)
    EXPECT_EQ(j["plan"][i]["expression"], plan[i].expression);
  EXPECT_EQ(j["next"], 1);
  // The page shows the steps the session core gives: the start text, then trial 1.
  EXPECT_EQ(j["step"]["kind"], "instructions");
  EXPECT_EQ(j["then"]["kind"], "trial");
  EXPECT_EQ(j["then"]["trial"], 1);
  EXPECT_FALSE(j["protocol"].contains("instructions_block_break"));  // no rule on the page
  // Prolific's parameters name the same person by PROLIFIC_PID.
  const json k = json::parse(w.Join(R"({"PROLIFIC_PID":"P01","STUDY_ID":"S1","SESSION_ID":"X9"})"));
  EXPECT_EQ(k["participant"], id);
  // A second server on the same study keeps the secret, so tokens survive a restart.
  WebStudy again(p_, dir_ / "study", urls_);
  EXPECT_EQ(again.Participant(j["token"]), id);
  EXPECT_EQ(fs::status(dir_ / "study" / "web_secret").permissions() & fs::perms::others_read,
            fs::perms::none);
}

TEST_F(WebStudyTest, SignedLinksAloneJoinWhenTheProtocolRequiresThem) {
  p_.online.require_signed_links = true;
  WebStudy w(p_, dir_ / "study", urls_);
  std::string secret;
  std::ifstream(dir_ / "study" / "web_secret") >> secret;
  const std::string sig = SignLink(secret, "p0a1b2c3d4e5");
  EXPECT_EQ(sig, w.LinkSignature("p0a1b2c3d4e5"));
  EXPECT_EQ(sig.size(), 24u);
  EXPECT_EQ(Status([&] { w.Join(R"({"participant":"p0a1b2c3d4e5","sig":")" + sig + "\"}"); }), 200);
  EXPECT_EQ(Status([&] { w.Join(R"({"participant":"p0a1b2c3d4e5"})"); }), 403);  // unsigned
  EXPECT_EQ(Status([&] { w.Join(R"({"participant":"p0a1b2c3d4e6","sig":")" + sig + "\"}"); }),
            403);  // another id's signature
  EXPECT_EQ(Status([&] { w.Join(R"({"PROLIFIC_PID":"X1","STUDY_ID":"S1"})"); }), 403);
}

TEST_F(WebStudyTest, JoinsAndSessionsOfOneParticipantAreRateLimited) {
  WebStudy w(p_, dir_ / "study", urls_);
  int joined = 0, limited = 0;
  for (int i = 0; i < 30; ++i)  // as fast as a script can: a burst of 10, then 1 a second
    (Status([&] { w.Join(R"({"participant":"R1"})"); }) == 200 ? joined : limited) += 1;
  EXPECT_GE(joined, 10);
  EXPECT_LE(joined, 12);
  EXPECT_EQ(joined + limited, 30);
  EXPECT_EQ(Status([&] { w.Join(R"({"participant":"R2"})"); }), 200);  // others are not
  const json a = json::parse(w.Join(R"({"participant":"R3"})"));
  int sessions = 0;
  for (int i = 0; i < 30; ++i)
    sessions +=
        Status([&] { w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"); }) == 200;
  EXPECT_GE(sessions, 10);
  EXPECT_LE(sessions, 12);
}

// The page is told how many refreshes each movie frame is held for at the rate it
// measured (session::RefreshesPerMovieFrame, movie_fps 30), and the store keeps it with the
// movie rate it gives beside what the browser said of itself.
TEST_F(WebStudyTest, TheSessionSaysHowLongEachMovieFrameIsHeldAtTheMeasuredRate) {
  const std::vector<std::pair<double, int>> rates = {{59.88, 2}, {144, 5}, {24, 1}};
  {
    WebStudy w(p_, dir_ / "study", urls_);
    const json a = json::parse(w.Join(R"({"participant":"H1"})"));
    for (const auto& [hz, hold] : rates) {
      const json r = json::parse(w.StartSession(
          a["token"], json{{"refresh_hz", hz}, {"client", {{"screenWidth", 1920}}}}.dump()));
      EXPECT_EQ(r["refreshes_per_movie_frame"], hold) << hz;
      EXPECT_GE(r["session"].get<long long>(), 1);
    }
  }
  const store::StudyStore read(dir_ / "study", store::Access::kRead);
  const std::vector<store::StoredSession> sessions = read.Sessions();
  ASSERT_EQ(sessions.size(), rates.size());
  for (size_t k = 0; k < rates.size(); ++k) {
    const json client = json::parse(sessions[k].info.client);
    EXPECT_EQ(client["screenWidth"], 1920);
    EXPECT_EQ(client["refreshesPerMovieFrame"], rates[k].second);
    EXPECT_DOUBLE_EQ(client["movieFpsShown"].get<double>(), rates[k].first / rates[k].second);
    EXPECT_DOUBLE_EQ(sessions[k].info.measured_refresh_hz, rates[k].first);
  }
}

TEST_F(WebStudyTest, ProlificJoinsMustNameTheProtocolsStudy) {
  p_.online.prolific_study_id = "S1";
  WebStudy w(p_, dir_ / "study", urls_);
  EXPECT_EQ(Status([&] { w.Join(R"({"PROLIFIC_PID":"X1","STUDY_ID":"S1"})"); }), 200);
  EXPECT_EQ(Status([&] { w.Join(R"({"PROLIFIC_PID":"X1","STUDY_ID":"S2"})"); }), 403);
  EXPECT_EQ(Status([&] { w.Join(R"({"PROLIFIC_PID":"X1"})"); }), 403);
  EXPECT_EQ(Status([&] { w.Join(R"({"participant":"X1"})"); }), 200);  // links not required
}

TEST_F(WebStudyTest, MalformedRequestsAre4xxWithOneLine) {
  WebStudy w(p_, dir_ / "study", urls_);
  EXPECT_EQ(Status([&] { w.Join("not json"); }), 400);
  EXPECT_EQ(Status([&] { w.Join("[1]"); }), 400);
  EXPECT_EQ(Status([&] { w.Join(R"({"participant":"../etc"})"); }), 400);
  EXPECT_EQ(Status([&] { w.Join(R"({"participant":"a","admin":true})"); }), 400);
  EXPECT_EQ(Status([&] { w.Join(std::string(20000, ' ')); }), 413);
  EXPECT_EQ(Status([&] { w.StartSession("nobody.123", R"({"refresh_hz":60,"client":{}})"); }), 401);
  const json j = json::parse(w.Join(R"({"participant":"P02"})"));
  const std::string forged = std::string(j["participant"]) + "." + std::string(64, '0');
  EXPECT_EQ(Status([&] { w.StartSession(forged, R"({"refresh_hz":60,"client":{}})"); }), 401);
  EXPECT_EQ(Status([&] { w.StartSession(j["token"], R"({"refresh_hz":1e400,"client":{}})"); }),
            400);
  // Found by the fuzzer: a user agent that is not a string (it was a 500).
  EXPECT_EQ(
      Status([&] { w.StartSession(j["token"], R"({"refresh_hz":60,"client":{"userAgent":1}})"); }),
      200);
  EXPECT_EQ(
      Status([&] { w.StartSession(j["token"], R"({"refresh_hz":60,"client":{"a":{"b":1}}})"); }),
      400);
  try {
    w.Join(R"({"participant":"a","x\u0001":1})");
    FAIL();
  } catch (const WebError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST_F(WebStudyTest, TrialsAreIdempotentInOrderAndScopedToTheirToken) {
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"A1"})"));
  const json b = json::parse(w.Join(R"({"participant":"B1"})"));
  const long long sa =
      json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  const long long sb =
      json::parse(w.StartSession(b["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  const json& plan = a["plan"];
  EXPECT_EQ(Status([&] { w.Trial(a["token"], Answer(sa, plan[1])); }), 409);  // not the next
  json r = json::parse(w.Trial(a["token"], Answer(sa, plan[0])));
  EXPECT_FALSE(r["duplicate"]);
  EXPECT_EQ(r["next"], 2);
  EXPECT_EQ(r["step"]["kind"], "trial");
  EXPECT_EQ(r["step"]["trial"], 2);
  r = json::parse(w.Trial(a["token"], Answer(sa, plan[0])));  // a retry
  EXPECT_TRUE(r["duplicate"]);
  EXPECT_EQ(w.trials_recorded(), 1);
  json other = json::parse(Answer(sa, plan[0]));  // a retry with the other answer
  other["response"] = "right";
  EXPECT_EQ(Status([&] { w.Trial(a["token"], other.dump()); }), 409);
  EXPECT_EQ(w.trials_recorded(), 1);
  EXPECT_EQ(Status([&] { w.Trial(b["token"], Answer(sa, b["plan"][0])); }), 403);  // A's session
  json wrong = json::parse(Answer(sa, plan[1]));
  wrong["a_left"] = !plan[1]["a_left"].get<bool>();
  EXPECT_EQ(Status([&] { w.Trial(a["token"], wrong.dump()); }), 409);
  EXPECT_EQ(Status([&] {
              w.Finish(
                  a["token"],
                  json{{"session", sa}, {"answers", {{"age", "30"}, {"hand", "left"}}}}.dump());
            }),
            409);  // trials remain
  (void)sb;
}

// The page makes up no step: a break comes with its text (the protocol's, else the session
// core's) and the step after it, and every reply says where a page that has just shown
// "welcome back" goes on (no break first).
TEST_F(WebStudyTest, ABreakComesWithItsTextAndTheStepAfterIt) {
  for (const std::string text : {"", "Rest a while."}) {
    p_.instructions_block_break = text;
    WebStudy w(p_, dir_ / ("study" + std::to_string(text.size())), urls_);
    const json a = json::parse(w.Join(R"({"participant":"A3"})"));
    const long long s =
        json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
    json r;
    for (size_t i = 0; i < a["plan"].size(); ++i) {
      r = json::parse(w.Trial(a["token"], Answer(s, a["plan"][i])));
      if (r["step"]["kind"] == "break") break;
    }
    ASSERT_EQ(r["step"]["kind"], "break");
    const int next = r["next"];
    EXPECT_EQ(next, 3);  // 2 pairs x 2 blocks: block 2 starts at trial 3
    EXPECT_EQ(r["step"]["trial"], next);
    EXPECT_EQ(r["step"]["text"], text.empty() ? std::string("Break. Press any key.") : text);
    const json stopped = {{"kind", "stopped"}, {"text", session::kStoppedText}, {"trial", 0}};
    const json pause = {
        {"kind", "pause"}, {"text", session::kPauseText}, {"trial", next}, {"stop", stopped}};
    const json trial = {{"kind", "trial"}, {"text", ""}, {"trial", next}, {"pause", pause}};
    EXPECT_EQ(r["step"]["then"], trial);
    EXPECT_EQ(r["resume"], trial);
    // The last answer sent again, as a reloaded page does: acknowledged, the same steps.
    const json again = json::parse(w.Trial(a["token"], Answer(s, a["plan"][next - 2])));
    EXPECT_TRUE(again["duplicate"]);
    EXPECT_EQ(again["step"], r["step"]);
    EXPECT_EQ(again["resume"], trial);
    // Within a block the next trial is the step, with or without "welcome back".
    const json in_block = json::parse(w.Trial(a["token"], Answer(s, a["plan"][next - 1])));
    EXPECT_EQ(in_block["step"], in_block["resume"]);
    EXPECT_EQ(in_block["step"]["kind"], "trial");
    EXPECT_FALSE(in_block["step"].contains("then"));
    EXPECT_EQ(in_block["step"]["pause"]["trial"], next + 1);  // each trial names its pause
    EXPECT_EQ(in_block["step"]["pause"]["stop"], stopped);
    EXPECT_FALSE(r["step"].contains("pause"));  // a break does not pause
  }
}

TEST_F(WebStudyTest, DroppedRefreshesRepeatTheTrialAndFinishingRefusesAJoin) {
  p_.online.max_repeat_fraction = 1;  // any trial may repeat (the cap: the test below)
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"A2"})"));
  const long long s =
      json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  json r = json::parse(w.Trial(a["token"], Answer(s, a["plan"][0], /*dropped=*/3)));
  EXPECT_TRUE(r["repeat"]);
  EXPECT_EQ(r["plan"].size(), a["plan"].size() + 1);
  while (r["next"].get<size_t>() <= r["plan"].size())
    r = json::parse(w.Trial(a["token"], Answer(s, r["plan"][r["next"].get<size_t>() - 1])));
  const std::string bad =
      json{{"session", s}, {"answers", {{"age", "x"}, {"hand", "left"}}}}.dump();
  EXPECT_EQ(Status([&] { w.Finish(a["token"], bad); }), 400);
  const std::string good =
      json{{"session", s}, {"answers", {{"age", "30"}, {"hand", "left"}}}}.dump();
  const json done = json::parse(w.Finish(a["token"], good));
  EXPECT_EQ(done["completion_code"].get<std::string>().size(), 10u);
  EXPECT_EQ(json::parse(w.Finish(a["token"], good)), done);  // a retry is harmless
  EXPECT_EQ(Status([&] { w.Join(R"({"participant":"A2"})"); }), 409);
}

TEST_F(WebStudyTest, OnlineOptionsFocusRepeatsRawIdsAndTheCompletionLink) {
  p_.repeat_dropped_trials = false;
  p_.online.repeat_focus_lost = true;
  p_.online.max_repeat_fraction = 1;
  p_.online.store_external_id = true;
  p_.online.completion_code = "C0DE42";
  p_.online.completion_url = "https://app.prolific.com/submissions/complete?cc=C0DE42";
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"PROLIFIC_PID":"5f00aa"})"));
  const long long s =
      json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  json dropped = json::parse(Answer(s, a["plan"][0], 2));
  json r = json::parse(w.Trial(a["token"], dropped.dump()));
  EXPECT_FALSE(r["repeat"]);  // dropped refreshes alone: not repeated by this protocol
  json lost = json::parse(Answer(s, r["plan"][1]));
  lost["focus_lost"] = 1;
  r = json::parse(w.Trial(a["token"], lost.dump()));
  EXPECT_TRUE(r["repeat"]);
  EXPECT_EQ(r["plan"].size(), a["plan"].size() + 1);
  while (r["next"].get<size_t>() <= r["plan"].size())
    r = json::parse(w.Trial(a["token"], Answer(s, r["plan"][r["next"].get<size_t>() - 1])));
  const json done = json::parse(w.Finish(
      a["token"], json{{"session", s}, {"answers", {{"age", "30"}, {"hand", "right"}}}}.dump()));
  EXPECT_EQ(done["completion_code"], "C0DE42");
  EXPECT_EQ(done["completion_url"], p_.online.completion_url);
}

// The server over HTTP, with two real (tiny) H.264 movies.
TEST_F(WebStudyTest, ServerServesOnlyItsFilesWithSecurityHeaders) {
  for (const auto& [movie, url] : urls_) {
    video::H264Mp4Writer wr(p_.stimuli / movie, {64, 64, 30, 20, "ultrafast", 1});
    for (int f = 0; f < 4; ++f)
      wr.Add(std::vector<uint8_t>(64 * 64 * 3, static_cast<uint8_t>(40 * f)));
    wr.Finish();
  }
  fs::create_symlink("/etc/passwd", p_.stimuli / "link.mp4");
  ServeOptions o;
  o.port = 0;
  o.quiet = true;
  // A clock that stands still: no bucket refills, however slowly the requests run on a
  // busy machine, so the 429 comes exactly when the burst is spent.
  o.rate_per_address = 1000;
  o.clock = [] { return std::chrono::steady_clock::time_point{}; };
  WebServer server(p_, dir_ / "study", o);
  std::thread t([&] { server.Run(); });
  httplib::Client c("127.0.0.1", server.port());
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("X-Content-Type-Options"), "nosniff");
  EXPECT_NE(page->get_header_value("Content-Security-Policy").find("default-src 'none'"),
            std::string::npos);
  EXPECT_EQ(c.Get("/movies/0.mp4")->status, 200);
  EXPECT_EQ(c.Get("/movies/9.mp4")->status, 404);
  for (const char* path :
       {"/static/../web_secret", "/static/..%2f..%2fweb_secret", "/study.sqlite",
        "/movies/link.mp4", "/static/app%2ejs/..", "/api/join", "/admin", "/static/appXjs"})
    EXPECT_EQ(c.Get(path)->status, 404) << path;
  EXPECT_EQ(c.Post("/api/join", R"({"participant":"Z1"})", "text/plain")->status, 415);
  EXPECT_EQ(c.Post("/api/join", std::string(40000, 'x'), "application/json")->status, 413);
  const auto join = c.Post("/api/join", R"({"participant":"Z1"})", "application/json");
  EXPECT_EQ(join->status, 200);
  EXPECT_EQ(join->get_header_value("Cache-Control"), "no-store");
  std::string secret;
  std::ifstream(dir_ / "study" / "web_secret") >> secret;
  ASSERT_EQ(secret.size(), 64u);
  EXPECT_EQ(join->body.find(secret), std::string::npos);
  EXPECT_EQ(page->body.find(secret), std::string::npos);
  // Rate limits: a burst of twice the rate (2,000 requests, of which the ones above
  // spent some), then 429 with Retry-After.
  int allowed = 0;
  std::string retry_after;
  for (int i = 0; i < 2100; ++i) {
    auto r = c.Get("/");
    ASSERT_TRUE(r);
    if (r->status == 429) {
      retry_after = r->get_header_value("Retry-After");
      break;
    }
    ++allowed;
  }
  EXPECT_GT(allowed, 1900);
  EXPECT_LT(allowed, 2000);
  EXPECT_EQ(retry_after, "1");
  server.Stop();
  t.join();
}

TEST_F(WebStudyTest, ServerRefusesAMovieThatLeadsOutOfItsFolder) {
  fs::create_symlink("/etc/hostname", p_.stimuli / "Happy_A.mp4");
  ServeOptions o;
  o.port = 0;
  try {
    WebServer server(p_, dir_ / "study", o);
    FAIL() << "a link out of the stimulus folder was served";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("leads out of the stimulus folder"), std::string::npos);
  }
}

}  // namespace
}  // namespace facestudy::web
