// The protocol's [catch] table: its kind by the design's kind, each bad declaration refused
// at its line, and the catch pairs ResolvePairs makes of the set's items (the frozen movies
// need not exist yet; the one spelling of their path is FrozenMoviePath).
#include "runner/protocol/catch_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "runner/protocol/protocol.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {

namespace fs = std::filesystem;
using CatchFile = test::TempDir;

// A protocol of design `kind` over the set in "set": [catch] on line 10, its keys from 11.
std::string CatchProtocol(const std::string& kind, const std::string& keys) {
  return "[study]\nname = \"c\"\nstimuli = \"set\"\nblocks = 2\nseed = 5\n\n[design]\nkind = \"" +
         kind + "\"\n\n[catch]\n" + keys;
}

// The set of `conditions` x `items` (I1, I2, ...), with a reference clip I<i>_capture.mp4
// for each item when `references`.
void WriteSet(const fs::path& dir, const std::vector<std::string>& conditions, int items,
              bool references) {
  test::WriteStandInSet(dir, conditions, items);
  if (!references) return;
  formats::StimulusManifest m = formats::ReadStimulusManifest(dir / "manifest.json");
  for (auto& e : m.expressions) {
    e.reference = e.name + "_capture.mp4";
    std::ofstream(dir / e.reference) << "";
  }
  formats::WriteStimulusManifest(m, dir / "manifest.json");
}

TEST_F(CatchFile, TheKindFollowsTheDesignAndTheTableKeepsItsLine) {
  protocol::Protocol p =
      protocol::ReadProtocol(Write("p.toml", CatchProtocol("pairs", "per_block = 2\n")));
  EXPECT_TRUE(p.catch_trials.any());
  EXPECT_EQ(p.catch_trials.per_block, 2);
  EXPECT_EQ(p.catch_trials.kind, "frozen");
  EXPECT_EQ(p.catch_trials.line, 10);
  p = protocol::ReadProtocol(Write("x.toml", CatchProtocol("xab", "per_block = 3\n")));
  EXPECT_EQ(p.catch_trials.kind, "identical");
  EXPECT_EQ(p.catch_trials.per_block, 3);
  // The paper's protocol (no [design]) is a pairs design; and no [catch]: no catch trials.
  p = protocol::ReadProtocol(
      Write("q.toml", std::string(test::kProtocol) + "\n[catch]\nper_block = 1\n"));
  EXPECT_EQ(p.catch_trials.kind, "frozen");
  EXPECT_FALSE(protocol::ReadProtocol(Write("r.toml", test::kProtocol)).catch_trials.any());
  EXPECT_EQ(protocol::ReadProtocol(Write("r.toml", test::kProtocol)).catch_trials.per_block, 0);
}

TEST_F(CatchFile, BadDeclarationsAreRefusedAtTheirLine) {
  auto refusal = [&](const std::string& text) {
    return test::ProtocolRefusal(Write("p.toml", text));
  };
  const struct {
    std::string text;
    int line;
    const char* needle;
  } cases[] = {
      {CatchProtocol("pairs", "per_block = 2\nkind = \"identical\"\n"), 12,
       "kind = \"identical\" needs an XAB design ([design] kind = \"xab\"), where a candidate can "
       "be the reference itself; a pairs design takes kind = \"frozen\""},
      {CatchProtocol("xab", "per_block = 2\nkind = \"frozen\"\n"), 12,
       "kind = \"frozen\" needs a pairs design; an XAB design takes kind = \"identical\""},
      {CatchProtocol("xab", "per_block = 2\nkind = \"offset\"\n"), 12,
       "kind = \"offset\" needs a pairs design; an XAB design takes kind = \"identical\""},
      // Offset without [audio]: the protocol plays no sound, said at the [catch] line.
      {CatchProtocol("pairs", "per_block = 2\nkind = \"offset\"\n"), 10,
       "[catch] kind = \"offset\" shows a clip out of sync with its sound, and this protocol "
       "plays none"},
      {CatchProtocol("pairs", "per_block = 2\nkind = \"blank\"\n"), 12,
       "kind = \"blank\": a catch trial is kind = \"frozen\""},
      {CatchProtocol("pairs", "per_block = 0\n"), 11,
       "per_block must be 1 to 20 (catch trials in every block; it is 0)"},
      {CatchProtocol("pairs", "per_block = 21\n"), 11, "per_block must be 1 to 20"},
      {CatchProtocol("pairs", "per_block = -3\n"), 11, "it is -3"},
      {CatchProtocol("pairs", "per_block = 1.5\n"), 11, "'per_block' has the wrong type"},
      {CatchProtocol("pairs", "kind = \"frozen\"\n"), 10, "missing key 'per_block'"},
      {CatchProtocol("pairs", "per_block = 2\nevery = 3\n"), 12, "unknown key 'every' in [catch]"},
      {"catch = 2\n" + std::string(test::kProtocol), 1, "catch must be a table"},
  };
  for (const auto& c : cases) {
    const auto [line, why] = refusal(c.text);
    EXPECT_EQ(line, c.line) << why;
    EXPECT_NE(why.find(c.needle), std::string::npos) << why;
  }
}

TEST_F(CatchFile, CatchCorrectBelowIsTakenWithCatchTrials) {
  const protocol::Protocol p = protocol::ReadProtocol(
      Write("p.toml",
            CatchProtocol("pairs", "per_block = 2\n\n[exclusion]\ncatch_correct_below = 0.8\n")));
  ASSERT_EQ(p.analysis.exclusions.size(), 1u);
  EXPECT_EQ(p.analysis.exclusions[0].name, "catch_correct_below");
  EXPECT_DOUBLE_EQ(p.analysis.exclusions[0].bound, 0.8);
  EXPECT_EQ(p.analysis.exclusions[0].line, 14);
  // [exclusion] before [catch] in the file: read in ReadProtocol's order all the same.
  const protocol::Protocol q =
      protocol::ReadProtocol(Write("q.toml", "[exclusion]\ncatch_correct_below = 0.75\n\n" +
                                                 CatchProtocol("pairs", "per_block = 1\n")));
  ASSERT_EQ(q.analysis.exclusions.size(), 1u);
  EXPECT_DOUBLE_EQ(q.analysis.exclusions[0].bound, 0.75);
}

TEST_F(CatchFile, FrozenMoviePathKeepsNamesSafeForFiles) {
  EXPECT_EQ(protocol::FrozenMoviePath("I1", "ours"), "catch/I1_ours_frozen.mp4");
  EXPECT_EQ(protocol::FrozenMoviePath("Happy face", "A-raw"), "catch/Happy_face_A-raw_frozen.mp4");
  EXPECT_EQ(protocol::FrozenMoviePath("../x", "v1.2/b"), "catch/___x_v1_2_b_frozen.mp4");
  EXPECT_EQ(protocol::OffsetMoviePath("Happy face", "ours"), "catch/Happy_face_ours_offset400.mp4");
}

TEST_F(CatchFile, ResolvePairsMakesOneCatchPairPerItemOfTheFirstCondition) {
  WriteSet(dir_ / "set", {"ours", "A", "B"}, 3, true);
  protocol::Protocol p =
      protocol::ReadProtocol(Write("p.toml", CatchProtocol("pairs", "per_block = 2\n")));
  protocol::ResolvePairs(p);  // the frozen movies do not exist: they are made before a session
  ASSERT_EQ(p.pairs.size(), 9u);
  ASSERT_EQ(p.catch_pairs.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const protocol::Pair& c = p.catch_pairs[static_cast<size_t>(i)];
    const std::string item = "I" + std::to_string(i + 1);
    EXPECT_EQ(c.expression, item);
    EXPECT_EQ(c.movie_a, item + "_ours.mp4");  // the moving clip: the right answer
    EXPECT_EQ(c.movie_b, "catch/" + item + "_ours_frozen.mp4");
    EXPECT_EQ(c.condition_a, "ours");
    EXPECT_EQ(c.condition_b, protocol::kFrozenCondition);
    EXPECT_TRUE(c.reference.empty());
    EXPECT_FALSE(fs::exists(dir_ / "set" / c.movie_b));
  }
  protocol::Protocol x =
      protocol::ReadProtocol(Write("x.toml", CatchProtocol("xab", "per_block = 1\n")));
  protocol::ResolvePairs(x);
  ASSERT_EQ(x.catch_pairs.size(), 3u);
  const protocol::Pair& c = x.catch_pairs[1];
  EXPECT_EQ(c.expression, "I2");
  EXPECT_EQ(c.movie_a, "I2_capture.mp4");  // the reference itself as a candidate: right
  EXPECT_EQ(c.movie_b, "I2_ours.mp4");
  EXPECT_EQ(c.condition_a, protocol::kIdenticalCondition);
  EXPECT_EQ(c.condition_b, "ours");
  EXPECT_EQ(c.reference, "I2_capture.mp4");
  // No [catch]: no catch pairs.
  protocol::Protocol none = protocol::ReadProtocol(Write(
      "n.toml",
      "[study]\nname = \"c\"\nstimuli = \"set\"\nblocks = 2\n\n[design]\nkind = \"pairs\"\n"));
  protocol::ResolvePairs(none);
  EXPECT_TRUE(none.catch_pairs.empty());
}

TEST_F(CatchFile, MoreCatchTrialsThanABlockHasTrialsAreRefusedAtTheTable) {
  WriteSet(dir_ / "set", {"ours", "A"}, 2, false);  // 2 items x 1 pair: 2 trials a block
  protocol::Protocol ok =
      protocol::ReadProtocol(Write("ok.toml", CatchProtocol("pairs", "per_block = 2\n")));
  protocol::ResolvePairs(ok);
  EXPECT_EQ(ok.catch_pairs.size(), 2u);
  protocol::Protocol p =
      protocol::ReadProtocol(Write("p.toml", CatchProtocol("pairs", "per_block = 3\n")));
  try {
    protocol::ResolvePairs(p);
    ADD_FAILURE() << "3 catch trials in a block of 2 trials accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 10) << e.what();
    EXPECT_NE(std::string(e.what()).find("p.toml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a block here has 2: use per_block = 1 to 2"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace facestudy
