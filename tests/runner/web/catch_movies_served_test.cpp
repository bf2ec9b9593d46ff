// The web server serves the catch trials' clips as it serves the design's: checked for a
// browser, numbered after the design's movies (which keep their numbers), their bytes
// the file's; and a participant's plan points its catch trials at them.
#include <gtest/gtest.h>
#include <httplib.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "facestudy/common/input_error.h"
#include "media/h264_writer.h"
#include "runner/web/web_server.h"
#include "tests/temp_dir.h"

namespace facestudy::web {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

class CatchMoviesServedTest : public test::TempDir {
 protected:
  void SetUp() override {
    TempDir::SetUp();
    fs::create_directories(dir_ / "stimuli" / "catch");
    p_.file = dir_ / "p.toml";
    p_.name = "catchtest";
    p_.stimuli = dir_ / "stimuli";
    p_.blocks = 2;
    p_.seed = 5;
    for (const std::string n : {"Happy", "Sad"}) {
      p_.pairs.push_back({n, n + "_A.mp4", n + "_B.mp4"});
      Movie(n + "_A.mp4", 40), Movie(n + "_B.mp4", 120);
      p_.catch_pairs.push_back(
          {n, n + "_A.mp4", "catch/" + n + "_A_frozen.mp4", "A", protocol::kFrozenCondition});
    }
    Movie("catch/Happy_A_frozen.mp4", 200), Movie("catch/Sad_A_frozen.mp4", 220);
  }
  // A 4-frame 64 x 64 H.264 movie of grey `shade`, so that each file's bytes differ.
  void Movie(const std::string& rel, int shade) {
    video::H264Mp4Writer w(p_.stimuli / rel, {64, 64, 30, 20, "ultrafast", 1});
    for (int f = 0; f < 4; ++f)
      w.Add(std::vector<uint8_t>(64 * 64 * 3, static_cast<uint8_t>(shade + f)));
    w.Finish();
  }
  std::string Bytes(const std::string& rel) {
    std::ifstream in(p_.stimuli / rel, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  ServeOptions Options() {
    ServeOptions o;
    o.port = 0;
    o.quiet = true;
    return o;
  }
  protocol::Protocol p_;
};

TEST_F(CatchMoviesServedTest, TheFrozenClipsAreServedAfterTheDesignsMovies) {
  WebServer server(p_, dir_ / "study", Options());
  std::thread t([&] { server.Run(); });
  httplib::Client c("127.0.0.1", server.port());
  // The design's four movies keep 0..3, in the pairs' order; the frozen clips are 4 and 5.
  const std::vector<std::string> order = {
      "Happy_A.mp4",           "Happy_B.mp4", "Sad_A.mp4", "Sad_B.mp4", "catch/Happy_A_frozen.mp4",
      "catch/Sad_A_frozen.mp4"};
  for (size_t i = 0; i < order.size(); ++i) {
    const auto r = c.Get("/movies/" + std::to_string(i) + ".mp4");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200) << order[i];
    EXPECT_EQ(r->body, Bytes(order[i])) << "/movies/" << i << ".mp4 is not " << order[i];
  }
  EXPECT_EQ(c.Get("/movies/6.mp4")->status, 404);
  server.Stop();
  t.join();
}

TEST_F(CatchMoviesServedTest, APlansCatchTrialsShowTheFrozenClip) {
  p_.catch_trials.per_block = 1, p_.catch_trials.kind = protocol::kFrozenCondition;
  WebServer server(p_, dir_ / "study", Options());
  std::thread t([&] { server.Run(); });
  httplib::Client c("127.0.0.1", server.port());
  const auto join = c.Post("/api/join", R"({"participant":"P1"})", "application/json");
  ASSERT_TRUE(join);
  ASSERT_EQ(join->status, 200) << join->body;
  const json plan = json::parse(join->body)["plan"];
  int frozen_shown = 0;
  for (const json& trial : plan) {
    const std::string item = trial["expression"];
    const std::string frozen = item == "Happy" ? "/movies/4.mp4" : "/movies/5.mp4";
    const std::string moving = item == "Happy" ? "/movies/0.mp4" : "/movies/2.mp4";
    if (trial["left"] != frozen && trial["right"] != frozen) continue;
    ++frozen_shown;  // a catch trial: the item's own clip against its frozen copy
    EXPECT_TRUE(trial["left"] == moving || trial["right"] == moving) << trial.dump();
  }
  EXPECT_EQ(frozen_shown, 2);  // one a block, two blocks
  server.Stop();
  t.join();
}

TEST_F(CatchMoviesServedTest, AFrozenClipNotYetMadeIsRefusedBeforeTheServerListens) {
  fs::remove(p_.stimuli / "catch/Sad_A_frozen.mp4");
  try {
    WebServer server(p_, dir_ / "study", Options());
    FAIL() << "served without its catch movie";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Sad_A_frozen.mp4: is missing"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace facestudy::web
