// The shipped protocols parse, and a bad protocol names its line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "facestudy/common/input_error.h"
#include "runner/protocol/protocol.h"
#include "runner/session/refreshes_per_movie_frame.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {
namespace fs = std::filesystem;

using test::kProtocol;
using test::ResolvedWithStandIns;
using test::TempDir;

using ProtocolTest = TempDir;

TEST_F(ProtocolTest, ShippedProtocolsAreValid) {
  const fs::path root = fs::path(FACESTUDY_SOURCE_DIR) / "protocols";
  const protocol::Protocol c = protocol::ReadProtocol(root / "curio2006.toml");
  EXPECT_EQ(c.blocks, 6);
  EXPECT_TRUE(c.pairs_from_manifest);
  EXPECT_EQ(session::RefreshesPerMovieFrame(c.refresh_hz, c.movie_fps), 3);
  EXPECT_EQ(c.questionnaire.size(), 6u);
  const protocol::Protocol q = protocol::ReadProtocol(root / "quick.toml");
  EXPECT_EQ(q.blocks, 2);
  EXPECT_EQ(q.expressions.size(), 4u);
  const protocol::Protocol x = protocol::ReadProtocol(root / "xab_example.toml");
  EXPECT_TRUE(x.design.xab());
  EXPECT_EQ(x.design.layout, "reference_above");
  EXPECT_EQ(x.design.question, protocol::kXabQuestion);
}

// three_way.toml runs every pair of A, B and A-raw over a set of the three (the demo's
// twelve expressions), and refuses the paper's set, which has no A-raw.
TEST_F(ProtocolTest, ThreeWayProtocolRunsAllItsPairs) {
  const fs::path file = fs::path(FACESTUDY_SOURCE_DIR) / "protocols" / "three_way.toml";
  protocol::Protocol p = protocol::ReadProtocol(file);
  EXPECT_TRUE(p.design.given);
  EXPECT_TRUE(p.pairs_from_manifest);
  EXPECT_EQ(p.blocks, 2);
  test::WriteStandInSet(dir_ / "three", {"A", "B", "A-raw"}, 12);
  protocol::ResolvePairs(p, dir_ / "three");
  const std::vector<std::pair<std::string, std::string>> all{
      {"A", "B"}, {"A", "A-raw"}, {"B", "A-raw"}};
  EXPECT_EQ(p.condition_pairs, all);
  EXPECT_EQ(p.pairs.size(), 36u);  // 12 items x 3 condition pairs: 72 trials in 2 blocks
  protocol::Protocol paper = protocol::ReadProtocol(file);
  test::WriteStandInSet(dir_ / "paper", {"A", "B"}, 12);
  try {
    protocol::ResolvePairs(paper, dir_ / "paper");
    ADD_FAILURE() << "a set without A-raw was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'A-raw'"), std::string::npos) << e.what();
  }
}

// acr_example.toml rates every clip of the paper's two techniques over the demo's twelve
// expressions: P.910's five points and a 0-100 slider, BT.500's screening declared.
TEST_F(ProtocolTest, TheAcrExampleRatesEveryClipOnTwoScales) {
  protocol::Protocol p =
      protocol::ReadProtocol(fs::path(FACESTUDY_SOURCE_DIR) / "protocols" / "acr_example.toml");
  EXPECT_EQ(p.design.kind, "acr");
  ASSERT_EQ(p.design.questions.size(), 2u);
  EXPECT_EQ(p.design.questions[0].scale.labels.back(), "Excellent");
  EXPECT_EQ(p.design.questions[1].scale.kind, "slider");
  ASSERT_EQ(p.analysis.exclusions.size(), 1u);
  EXPECT_EQ(p.analysis.exclusions[0].name, "bt500_outside_above");
  test::WriteStandInSet(dir_ / "demo", {"A", "B"}, 12);
  protocol::ResolvePairs(p, dir_ / "demo");
  EXPECT_EQ(p.pairs.size(), 24u);  // 12 items x 2 conditions: 48 trials in 2 blocks
}

TEST_F(ProtocolTest, BadProtocolsNameTheLine) {
  auto expect = [&](const std::string& text, int line, const std::string& needle) {
    const fs::path f = Write("p.toml", text);
    try {
      protocol::ReadProtocol(f);
      ADD_FAILURE() << needle;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  std::string p = kProtocol;
  expect(p + "\n[keys]\nleft = \"LEFT\"\ncolour = \"red\"\n", 15, "unknown key 'colour' in [keys]");
  // A key the presenter cannot read would leave the session unanswerable; two equal keys
  // would store every answer as one side.
  expect(p + "\n[keys]\nleft = \"NOTAKEY\"\n", 14, "left = \"NOTAKEY\" is not a key name");
  expect(p + "\n[keys]\nleft = \"RIGHT\"\nright = \"RIGHT\"\n", 15,
         "left and right are both RIGHT");
  std::string ratio = kProtocol;
  ratio.replace(ratio.find("refresh_hz = 90"), 15, "refresh_hz = 75");
  expect(ratio, 10, "refresh_hz 75 is not an integer multiple of movie_fps 30");
  // Numbers that size work have limits, and a value never wraps.
  std::string many = kProtocol;
  many.replace(many.find("blocks = 6"), 10, "blocks = 2000000000");
  expect(many, 3, "blocks must be 1 to 1000");
  std::string huge = kProtocol;
  huge.replace(huge.find("refresh_hz = 90"), 15, "refresh_hz = 3000000000");
  expect(huge, 10, "'refresh_hz' = 3000000000 is out of range");
  std::string odd = kProtocol;
  odd.replace(odd.find("blocks = 6"), 10, "blocks = 5");
  expect(odd, 3, "cannot be counterbalanced over 5 blocks");
  expect("[study\nname = 1\n", 1, "");
  std::string size = kProtocol;  // [display] is lines 9-11
  expect(size + "pair_width_deg = 17.0\n", 9, "give both or neither");
  expect(size + "pair_width_deg = 17.0\nviewing_distance_cm = 80.0\nmonitor_width_mm = -5.0\n", 14,
         "monitor_width_mm must not be negative");
  expect(size + "pair_width_deg = 200.0\nviewing_distance_cm = 80.0\n", 12,
         "pair_width_deg must be under 180 degrees");
  const protocol::Protocol sized = protocol::ReadProtocol(
      Write("sized.toml", size + "pair_width_deg = 17.0\nviewing_distance_cm = 80.0\n"));
  EXPECT_DOUBLE_EQ(sized.pair_width_deg, 17.0);
  EXPECT_DOUBLE_EQ(sized.viewing_distance_cm, 80.0);
  EXPECT_DOUBLE_EQ(sized.monitor_width_mm, 0.0);
}

}  // namespace
}  // namespace facestudy
