// An online study as WebStudy runs it, without a browser: the cap on repeats,
// counterbalancing cells with their quota and abandoned places given again, the device
// check and consent before a session, the Prolific ids kept apart, the dashboard's state,
// approvals, and the dashboard's door (token, cookie, rate limit) over HTTP.
#include <gtest/gtest.h>
#include <httplib.h>
#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <thread>

#include "media/h264_writer.h"
#include "runner/schedule/schedule.h"
#include "runner/store/study_store.h"
#include "runner/web/admin_state.h"
#include "runner/web/approvals.h"
#include "runner/web/device_check.h"
#include "runner/web/web_server.h"
#include "tests/runner/web/web_study_fixture.h"

namespace facestudy::web {
namespace {

std::string FileText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

unsigned Mode(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? st.st_mode & 0777 : 0;
}

// Answers every trial left of participant `a` (a Join's reply), then the questionnaire.
void Complete(WebStudy& w, const json& a, long long session, double rt_s = 0.8) {
  json r = a;
  while (r["next"].get<size_t>() <= r["plan"].size()) {
    json body = json::parse(WebStudyTest::Answer(session, r["plan"][r["next"].get<size_t>() - 1]));
    body["rt_s"] = rt_s;
    r = json::parse(w.Trial(a["token"], body.dump()));
  }
  w.Finish(a["token"],
           json{{"session", session}, {"answers", {{"age", "30"}, {"hand", "left"}}}}.dump());
}

long long Session(WebStudy& w, const json& a) {
  return json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
}

const char* kGoodDevice =
    R"({"webcodecs":true,"audio":true,"width":1280,"height":800,"refresh_hz":60,"decode_s":0.2,)"
    R"("clip_s":2,"mobile":false,"touch":false})";

TEST_F(WebStudyTest, RepeatsStopAtTheDeclaredShareOfTrialsAndTheDropsAreKept) {
  p_.online.max_repeat_fraction = 0.5;  // of 4 trials: 2 repeats at most
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"Cap1"})"));
  const long long s =
      json::parse(w.StartSession(a["token"], R"({"refresh_hz":60,"client":{}})"))["session"];
  json r = a;
  std::vector<bool> repeated;
  while (r["next"].get<size_t>() <= r["plan"].size()) {
    r = json::parse(
        w.Trial(a["token"], Answer(s, r["plan"][r["next"].get<size_t>() - 1], /*dropped=*/2)));
    repeated.push_back(r["repeat"]);
  }
  EXPECT_EQ(std::count(repeated.begin(), repeated.end(), true), 2);
  EXPECT_EQ(r["plan"].size(), 6u);  // 4 trials and their 2 repeats, every answer recorded
  const store::StudyStore st(dir_ / "study", store::Access::kRead);
  const auto trials = st.Trials(/*include_superseded=*/true);
  EXPECT_EQ(trials.size(), 6u);
  for (const auto& t : trials) EXPECT_EQ(t.refreshes_dropped, 2);
}

TEST_F(WebStudyTest, CellsFillEvenlyUpToTheirQuotaAndAnAbandonedPlaceIsGivenAgain) {
  p_.online.cells = 2, p_.online.quota_per_cell = 2, p_.online.abandon_after_minutes = 10;
  WallClock::time_point now = WallClock::now();
  WebStudy w(p_, dir_ / "study", urls_);
  w.SetClock([&] { return now; });
  std::vector<json> joined;
  for (const char* id : {"C1", "C2", "C3", "C4"})
    joined.push_back(json::parse(w.Join(json{{"participant", id}}.dump())));
  std::vector<int> cells;
  for (const json& j : joined) cells.push_back(j["online"]["cell"]);
  EXPECT_EQ(cells, (std::vector<int>{1, 2, 1, 2}));
  // One plan per cell; cell 2 mirrors cell 1's sides.
  EXPECT_EQ(joined[0]["plan"], joined[2]["plan"]);
  ASSERT_EQ(joined[0]["plan"].size(), joined[1]["plan"].size());
  for (size_t i = 0; i < joined[0]["plan"].size(); ++i) {
    EXPECT_EQ(joined[0]["plan"][i]["expression"], joined[1]["plan"][i]["expression"]);
    EXPECT_NE(joined[0]["plan"][i]["a_left"], joined[1]["plan"][i]["a_left"]);
  }
  EXPECT_EQ(Status([&] { w.Join(R"({"participant":"C5"})"); }), 409);  // every place held
  Complete(w, joined[0], Session(w, joined[0]));
  now += std::chrono::minutes(11);  // C2, C3, C4 silent past the limit: their places free
  for (const json& j : {joined[2], joined[3]})  // C3 and C4 come back in time
    w.Device(j["token"], kGoodDevice);
  const json c5 = json::parse(w.Join(R"({"participant":"C5"})"));
  EXPECT_EQ(c5["online"]["cell"], 2);  // C2's place
  EXPECT_EQ(Status([&] { w.Join(R"({"participant":"C6"})"); }), 409);
  // C2 may still come back, in its own cell, with its own plan.
  const json again = json::parse(w.Join(R"({"participant":"C2"})"));
  EXPECT_EQ(again["online"]["cell"], 2);
  EXPECT_EQ(again["plan"], joined[1]["plan"]);
  const json state = json::parse(w.AdminState(false));
  EXPECT_EQ(state["cells"][0]["finished"], 1);
  EXPECT_EQ(state["cells"][0]["in_progress"], 1);
  EXPECT_EQ(state["cells"][1]["in_progress"], 3);  // C2 back, C4, C5
}

TEST_F(WebStudyTest, TheDeviceCheckTurnsAwayInWordsAndGatesTheSession) {
  p_.online.screen_out_code = "NOPE42";
  p_.online.min_width_px = 1000;
  p_.online.devices = "desktop";
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"PROLIFIC_PID":"5f00aa","STUDY_ID":"s1"})"));
  json bad = json::parse(kGoodDevice);
  bad["webcodecs"] = false, bad["width"] = 800, bad["mobile"] = true;
  const json v = json::parse(w.Device(a["token"], bad.dump()));
  EXPECT_FALSE(v["passed"]);
  EXPECT_EQ(v["failed"], (json{"webcodecs", "window", "device"}));
  EXPECT_NE(v["reasons"][0].get<std::string>().find("cannot decode the study's videos"),
            std::string::npos);
  EXPECT_NE(v["reasons"][1].get<std::string>().find("800 x 800 pixels"), std::string::npos);
  EXPECT_NE(v["reasons"][1].get<std::string>().find("1000 pixels wide"), std::string::npos);
  EXPECT_EQ(v["screen_out_code"], "NOPE42");
  EXPECT_EQ(v["screen_out_url"], "https://app.prolific.com/submissions/complete?cc=NOPE42");
  EXPECT_EQ(Status([&] { Session(w, a); }), 403);
  EXPECT_TRUE(json::parse(w.Device(a["token"], kGoodDevice))["passed"]);  // a bigger window
  EXPECT_EQ(Status([&] { Session(w, a); }), 200);
  const auto stored = store::StudyStore(dir_ / "study", store::Access::kRead).OnlineParticipants();
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].device_passed, 1);
  EXPECT_EQ(json::parse(stored[0].device_check)["width"], 1280);
  EXPECT_EQ(Status([&] { w.Device(a["token"], R"({"webcodecs":true})"); }), 400);
}

TEST(DeviceCheck, SlowDecodingLowRefreshAndMissingSoundAreEachTheirReason) {
  protocol::Protocol p;
  p.movie_fps = 30;
  DeviceFindings f;
  f.webcodecs = true, f.width_px = 800, f.height_px = 600, f.refresh_hz = 60;
  f.decode_s = 0.7, f.clip_s = 2;  // two clips take 1.4 s of 2: under 0.8 of real time
  EXPECT_TRUE(JudgeDevice(p, f, 2).passed);
  f.decode_s = 0.9;  // 1.8 s of 2
  DeviceVerdict v = JudgeDevice(p, f, 2);
  EXPECT_EQ(v.failed, (std::vector<std::string>{"decode"}));
  EXPECT_NE(v.reasons[0].find("too slow"), std::string::npos);
  f.decode_s = 0.2, f.refresh_hz = 24;
  EXPECT_EQ(JudgeDevice(p, f, 3).failed, (std::vector<std::string>{"refresh"}));
  f.refresh_hz = 60;
  p.audio.play = protocol::SoundClip::kLeft;
  EXPECT_EQ(JudgeDevice(p, f, 2).failed, (std::vector<std::string>{"audio"}));
}

TEST_F(WebStudyTest, ConsentComesBeforeTheSessionAndIsStoredWithItsTime) {
  p_.online.consent = "You agree.";
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"K1"})"));
  EXPECT_EQ(a["online"]["consent"], "You agree.");
  EXPECT_FALSE(a["online"]["consented"]);
  EXPECT_EQ(Status([&] { Session(w, a); }), 403);
  EXPECT_EQ(Status([&] { w.Consent(a["token"], R"({"accepted":false})"); }), 400);
  w.Consent(a["token"], R"({"accepted":true})");
  EXPECT_EQ(Status([&] { Session(w, a); }), 200);
  EXPECT_TRUE(json::parse(w.Join(R"({"participant":"K1"})"))["online"]["consented"]);
  const auto stored = store::StudyStore(dir_ / "study", store::Access::kRead).OnlineParticipants();
  EXPECT_EQ(stored[0].consented.size(), 19u);  // "YYYY-MM-DD HH:MM:SS"
}

TEST_F(WebStudyTest, ProlificIdsAreKeptApartReadableByTheOwnerOnlyAndApprovalsUseThem) {
  p_.analysis.exclusions = {{"median_rt_below", 0.3, 0}};
  {
    WebStudy w(p_, dir_ / "study", urls_);
    const json ok =
        json::parse(w.Join(R"({"PROLIFIC_PID":"5fAAAA01","STUDY_ID":"st1","SESSION_ID":"se1"})"));
    Complete(w, ok, Session(w, ok));
    const json fast = json::parse(w.Join(R"({"PROLIFIC_PID":"5fBBBB02"})"));
    Complete(w, fast, Session(w, fast), /*rt_s=*/0.1);  // excluded: median rt 0.1 s
    const json away = json::parse(w.Join(R"({"PROLIFIC_PID":"5fCCCC03"})"));
    json bad = json::parse(kGoodDevice);
    bad["webcodecs"] = false;
    w.Device(away["token"], bad.dump());
    const json left = json::parse(w.Join(R"({"PROLIFIC_PID":"5fDDDD04"})"));
    w.Trial(left["token"], WebStudyTest::Answer(Session(w, left), left["plan"][0]));
    const json lab = json::parse(w.Join(R"({"participant":"lab7"})"));  // not Prolific's
  }
  const fs::path ids = dir_ / "study" / "prolific_ids.csv";
  EXPECT_EQ(Mode(ids), 0600u);
  EXPECT_NE(FileText(ids).find("5fAAAA01,st1,se1"), std::string::npos);
  EXPECT_EQ(FileText(ids).find("lab7"), std::string::npos);
  // No Prolific id in the store, which every export reads.
  EXPECT_EQ(FileText(dir_ / "study" / "study.sqlite").find("5fAAAA01"), std::string::npos);
  const ApprovalsSummary s = WriteApprovals({dir_ / "study", {}, dir_ / "out"});
  EXPECT_EQ(s.approve, (std::vector<std::string>{"5fAAAA01"}));
  ASSERT_EQ(s.review.size(), 3u);
  std::map<std::string, std::string> reasons;
  for (const Review& r : s.review) reasons[r.prolific_pid] = r.reason + ": " + r.detail;
  EXPECT_EQ(reasons["5fBBBB02"].rfind("excluded: by the study's rules: median_rt_below 0.3", 0),
            0u);
  EXPECT_EQ(reasons["5fCCCC03"].rfind("screened out: This browser cannot decode", 0), 0u);
  EXPECT_EQ(reasons["5fDDDD04"].rfind("did not finish: 1 of 4 trials answered", 0), 0u);
  EXPECT_EQ(FileText(dir_ / "out" / "approve.csv"), "participant_id\n5fAAAA01\n");
  EXPECT_EQ(Mode(dir_ / "out" / "approve.csv"), 0600u);
  EXPECT_EQ(Mode(dir_ / "out" / "review.csv"), 0600u);
  EXPECT_EQ(s.BriefReport().substr(0, 34),
            "1 submission to approve (" + (dir_ / "out").string().substr(0, 9));
}

TEST_F(WebStudyTest, TheDashboardCountsStatesAndHidesTheResultsUnlessAsked) {
  WebStudy w(p_, dir_ / "study", urls_);
  const json a = json::parse(w.Join(R"({"participant":"D1"})"));
  const long long s = json::parse(w.StartSession(
      a["token"],
      R"({"refresh_hz":60,"client":{"userAgent":"<script>alert(1)</script>"}})"))["session"];
  w.Trial(a["token"], Answer(s, a["plan"][0], /*dropped=*/5));
  json state = json::parse(w.AdminState(false));
  EXPECT_EQ(state["counts"]["in progress"], 1);
  const json& p = state["participants"][0];
  EXPECT_EQ(p["state"], "in progress");
  EXPECT_EQ(p["trials_answered"], 1);
  EXPECT_EQ(p["browser"], "<script>alert(1)</script>");     // data: the page sets it as text
  EXPECT_DOUBLE_EQ(p["dropped_share"].get<double>(), 0.1);  // 5 of 50 refreshes
  EXPECT_FALSE(state.contains("results"));
  state = json::parse(w.AdminState(true));
  ASSERT_EQ(state["results"].size(), 1u);
  EXPECT_EQ(state["results"][0]["trials"], 1);
}

TEST(AdminState, BrowserNamesAreShortAndSayHeadless) {
  EXPECT_EQ(BrowserName("Mozilla/5.0 (X11; Linux x86_64) AppleWebKit/537.36 (KHTML, like Gecko) "
                        "HeadlessChrome/120.0.6099.224 Safari/537.36"),
            "Chrome 120 (headless)");
  EXPECT_EQ(BrowserName("Mozilla/5.0 (Windows NT 10.0) AppleWebKit/537.36 Chrome/121.0 "
                        "Safari/537.36 Edg/121.0.2277.83"),
            "Edge 121");
  EXPECT_EQ(BrowserName("Mozilla/5.0 (X11; Linux x86_64; rv:121.0) Gecko/20100101 Firefox/121.0"),
            "Firefox 121");
  EXPECT_EQ(
      BrowserName("Mozilla/5.0 (iPhone; CPU iPhone OS 17_2 like Mac OS X) AppleWebKit/605.1.15 "
                  "Version/17.2 Mobile/15E148 Safari/604.1"),
      "Safari 17 (mobile)");
}

// The dashboard's door over HTTP: 401 without the token, the token once for a cookie
// (never kept in a URL), wrong tokens rate-limited.
TEST_F(WebStudyTest, TheDashboardOpensOnlyToItsTokenAndRateLimitsWrongOnes) {
  for (const auto& [movie, url] : urls_) {
    video::H264Mp4Writer wr(p_.stimuli / movie, {64, 64, 30, 20, "ultrafast", 1});
    for (int f = 0; f < 4; ++f)
      wr.Add(std::vector<uint8_t>(64 * 64 * 3, static_cast<uint8_t>(40 * f)));
    wr.Finish();
  }
  ServeOptions o;
  o.port = 0;
  o.quiet = true;
  o.admin_token = std::string(32, 'a') + "b";
  o.clock = [] { return std::chrono::steady_clock::time_point{}; };  // no bucket refills
  WebServer server(p_, dir_ / "study", o);
  std::thread t([&] { server.Run(); });
  httplib::Client c("127.0.0.1", server.port());
  for (const char* path :
       {"/admin", "/admin/api/state", "/admin/admin.js", "/admin/export/trials.csv"}) {
    const auto r = c.Get(path);
    EXPECT_EQ(r->status, 401) << path;
    EXPECT_EQ(r->body, "unauthorized\n") << path;
  }
  const auto in = c.Get("/admin?token=" + o.admin_token);
  EXPECT_EQ(in->status, 303);
  EXPECT_EQ(in->get_header_value("Location"), "/admin");
  const std::string cookie = in->get_header_value("Set-Cookie");
  EXPECT_NE(cookie.find("HttpOnly"), std::string::npos);
  EXPECT_NE(cookie.find("SameSite=Strict"), std::string::npos);
  EXPECT_EQ(cookie.find(o.admin_token), std::string::npos);
  const httplib::Headers with = {{"Cookie", cookie.substr(0, cookie.find(';'))}};
  const auto state = c.Get("/admin/api/state", with);
  EXPECT_EQ(state->status, 200);
  EXPECT_EQ(json::parse(state->body)["study"], "webtest");
  EXPECT_EQ(c.Get("/admin", with)->get_header_value("Content-Type"), "text/html; charset=utf-8");
  int unauthorized = 0, limited = 0;
  for (int i = 0; i < 100; ++i) {
    const int status = c.Get("/admin?token=wrong" + std::to_string(i))->status;
    unauthorized += status == 401;
    limited += status == 429;
  }
  EXPECT_EQ(unauthorized, 9);  // 10 tokens at once, the right one above among them
  EXPECT_EQ(limited, 91);
  EXPECT_EQ(c.Get("/admin?token=" + o.admin_token)->status, 429);  // the address waits
  EXPECT_EQ(c.Get("/admin/api/state", with)->status, 200);         // a right cookie does not
  server.Stop();
  t.join();
}

}  // namespace
}  // namespace facestudy::web
