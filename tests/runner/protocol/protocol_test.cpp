// Protocols read against their limits and against the stimulus set they name.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "facestudy/common/input_error.h"
#include "runner/protocol/protocol.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {
namespace fs = std::filesystem;

using test::kProtocol;
using ProtocolFile = test::TempDir;

// Protocols that parse but cannot mean what they say: each refused at its line.
TEST_F(ProtocolFile, ContradictionsAndImpossibleValuesAreRefused) {
  auto refusal = [&](const std::string& text) {
    return test::ProtocolRefusal(Write("p.toml", text));
  };
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = kProtocol;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::string q = "\n[[questionnaire]]\nid = \"age\"\ntype = \"number\"\n";
  const struct {
    std::string text;
    int line;
    const char* needle;
  } cases[] = {
      {with("\"A3\", \"A4\"]", "\"A3\",\n  \"A1\"]"), 8, "expression 'A1' is listed twice"},
      {kProtocol + q + q, 18, "questionnaire id 'age' is used twice"},
      {with("[pairs]", "[pairs]\nfrom_manifest = true"), 8, "exclude each other"},
      {std::string(kProtocol) + "monitor_width_mm = 0\n", 12, "monitor_width_mm must be positive"},
      {std::string(kProtocol) + "viewing_distance_cm = nan\n", 12, "must be finite"},
      {with("seed = 11", "seed = -3"), 4, "seed -3 is negative: it must be 0 to 2^63-1"},
      // A rate of 0 is not "not an integer multiple": it is no rate.
      {with("movie_fps = 30", "movie_fps = 0"), 11, "movie_fps must be positive (it is 0)"},
      {with("refresh_hz = 90", "refresh_hz = -60"), 10, "refresh_hz must be positive (it is -60)"},
  };
  for (const auto& c : cases) {
    const auto [line, why] = refusal(c.text);
    EXPECT_EQ(line, c.line) << why;
    EXPECT_NE(why.find(c.needle), std::string::npos) << why;
  }
  // from_manifest = false beside a list is no contradiction.
  EXPECT_EQ(refusal(with("[pairs]", "[pairs]\nfrom_manifest = false")).second, "accepted");
}

// The manifest's movies at another rate than movie_fps: each frame would be held for
// the wrong number of refreshes (25 fps movies at 30 fps run 20 % fast).
TEST_F(ProtocolFile, AStimulusSetAtAnotherFrameRateIsRefused) {
  fs::create_directories(dir_ / "set");
  std::string movies;
  for (const char* e : {"A1", "A2", "A3", "A4"}) {
    for (const char* side : {"A", "B"}) Write(std::string("set/") + e + "_" + side + ".mp4", "");
    movies += std::string(movies.empty() ? "" : ", ") + "{\"name\": \"" + e +
              "\", \"movies\": {\"A\": \"" + e + "_A.mp4\", \"B\": \"" + e + "_B.mp4\"}}";
  }
  protocol::Protocol p = protocol::ReadProtocol(Write("p.toml", kProtocol));
  Write("set/manifest.json", "{\"fps\": 30, \"expressions\": [" + movies + "]}");
  ASSERT_NO_THROW(protocol::ResolvePairs(p, dir_ / "set"));
  EXPECT_EQ(p.pairs.size(), 4u);
  Write("set/manifest.json", "{\"fps\": 25, \"expressions\": [" + movies + "]}");
  try {
    protocol::ResolvePairs(p, dir_ / "set");
    ADD_FAILURE() << "25 fps movies accepted for movie_fps = 30";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir_ / "set" / "manifest.json").string());
    EXPECT_EQ(e.place(), "fps");
    EXPECT_NE(std::string(e.what()).find("its movies are 25 fps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace facestudy
