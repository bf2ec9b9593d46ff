// Catch trials in the schedule: every block holds its per_block catch trials, never first
// and never two in a row; their items cycle through the set's items; the right clip is on
// the left in exactly half of them; and the trials of the design keep the order and the
// sides they have without catch trials (the demo's plans stay as they were).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "facestudy/formats/stimulus_manifest.h"
#include "runner/protocol/protocol.h"
#include "runner/schedule/schedule.h"
#include "runner/session/session.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {
namespace fs = std::filesystem;

using CatchScheduleTest = test::TempDir;

std::string CatchProtocol(const std::string& kind, int blocks, int per_block) {
  return "[study]\nname = \"c\"\nstimuli = \"set\"\nblocks = " + std::to_string(blocks) +
         "\nseed = 9\n\n[design]\nkind = \"" + kind +
         "\"\n\n[catch]\nper_block = " + std::to_string(per_block) + "\n";
}

// The set: ours, A and B x `items` items, with a reference clip per item.
void WriteSet(const fs::path& dir, int items) {
  test::WriteStandInSet(dir, {"ours", "A", "B"}, items);
  formats::StimulusManifest m = formats::ReadStimulusManifest(dir / "manifest.json");
  for (auto& e : m.expressions) {
    e.reference = e.name + "_capture.mp4";
    std::ofstream(dir / e.reference) << "";
  }
  formats::WriteStimulusManifest(m, dir / "manifest.json");
}

std::vector<schedule::PlannedTrial> Regular(const std::vector<schedule::PlannedTrial>& s) {
  std::vector<schedule::PlannedTrial> out;
  for (const auto& t : s)
    if (t.catch_kind.empty()) out.push_back(t);
  return out;
}

TEST_F(CatchScheduleTest, TheTrialsOfTheDesignStayAsTheyWereWithoutCatchTrials) {
  WriteSet(dir_ / "set", 4);
  protocol::Protocol p = protocol::ReadProtocol(Write("p.toml", CatchProtocol("pairs", 4, 3)));
  protocol::ResolvePairs(p);
  protocol::Protocol without = p;
  without.catch_trials = {}, without.catch_pairs.clear();
  for (const char* id : {"P01", "P02", "S17", "x"}) {
    const auto s = schedule::MakeSchedule(p, id);
    const auto plain = schedule::MakeSchedule(without, id);
    ASSERT_EQ(plain.size(), 4u * 12u);
    ASSERT_EQ(s.size(), plain.size() + 4u * 3u) << id;
    const auto regular = Regular(s);
    ASSERT_EQ(regular.size(), plain.size()) << id;
    for (size_t i = 0; i < plain.size(); ++i) {
      EXPECT_EQ(regular[i].expression, plain[i].expression) << id << " " << i;
      EXPECT_EQ(regular[i].block, plain[i].block) << id << " " << i;
      EXPECT_EQ(regular[i].a_left, plain[i].a_left) << id << " " << i;
      EXPECT_EQ(regular[i].condition_a, plain[i].condition_a) << id << " " << i;
      EXPECT_EQ(regular[i].condition_b, plain[i].condition_b) << id << " " << i;
    }
    // Numbered 1..n in presentation order, catch trials included; the same every time.
    for (size_t i = 0; i < s.size(); ++i) EXPECT_EQ(s[i].index, static_cast<int>(i) + 1);
    const auto again = schedule::MakeSchedule(p, id);
    for (size_t i = 0; i < s.size(); ++i) {
      EXPECT_EQ(again[i].expression, s[i].expression);
      EXPECT_EQ(again[i].catch_kind, s[i].catch_kind);
      EXPECT_EQ(again[i].a_left, s[i].a_left);
    }
  }
}

TEST_F(CatchScheduleTest, EveryBlockHoldsItsCatchTrialsNeverFirstNorTwoInARow) {
  WriteSet(dir_ / "set", 4);  // 12 trials of the design a block
  for (int per_block : {1, 2, 5, 12}) {
    protocol::Protocol p =
        protocol::ReadProtocol(Write("p.toml", CatchProtocol("pairs", 6, per_block)));
    protocol::ResolvePairs(p);
    std::set<std::vector<int>> placements;  // the catch trials' indices, per participant
    for (int k = 1; k <= 20; ++k) {
      const std::string id = "P" + std::to_string(k);
      const auto s = schedule::MakeSchedule(p, id);
      const std::string what = id + ", " + std::to_string(per_block) + " a block";
      std::vector<int> in_block(7, 0), at;
      int left = 0, total = 0;
      for (size_t i = 0; i < s.size(); ++i) {
        if (s[i].catch_kind.empty()) continue;
        ++total, ++in_block[static_cast<size_t>(s[i].block)], at.push_back(s[i].index);
        left += s[i].a_left;
        EXPECT_EQ(s[i].catch_kind, "frozen") << what;
        EXPECT_EQ(s[i].condition_a, "ours") << what;  // the design's first condition
        EXPECT_EQ(s[i].condition_b, protocol::kFrozenCondition) << what;
        ASSERT_GT(i, 0u) << what;
        EXPECT_EQ(s[i - 1].block, s[i].block)
            << what << ": a catch trial opens block " << s[i].block;
        EXPECT_TRUE(s[i - 1].catch_kind.empty()) << what << ": two in a row at " << s[i].index;
      }
      for (int b = 1; b <= 6; ++b) EXPECT_EQ(in_block[static_cast<size_t>(b)], per_block) << what;
      EXPECT_EQ(left * 2, total) << what << ": the right clip on the left in half of them";
      placements.insert(at);
      // The items: each once in every round of four, never the same twice in a row.
      std::vector<std::string> items;
      for (const auto& t : s)
        if (!t.catch_kind.empty()) items.push_back(t.expression);
      for (size_t r = 0; r + 4 <= items.size(); r += 4)
        EXPECT_EQ(std::set<std::string>(items.begin() + r, items.begin() + r + 4).size(), 4u)
            << what << ": round " << r / 4;
      for (size_t i = 1; i < items.size(); ++i) EXPECT_NE(items[i], items[i - 1]) << what;
    }
    if (per_block < 12) {
      EXPECT_GT(placements.size(), 10u) << per_block << ": drawn per participant";
    }
  }
}

TEST_F(CatchScheduleTest, MoreCatchTrialsThanTrialsStillNeverOpenABlock) {
  WriteSet(dir_ / "set", 1);
  protocol::Protocol p = protocol::ReadProtocol(Write("p.toml", CatchProtocol("pairs", 2, 3)));
  protocol::ResolvePairs(p);     // 1 item x 3 condition pairs: 3 trials a block
  p.catch_trials.per_block = 7;  // more than ResolvePairs allows: the schedule copes
  const auto s = schedule::MakeSchedule(p, "P01");
  ASSERT_EQ(s.size(), 2u * (3u + 7u));
  int catches = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i].catch_kind.empty()) continue;
    ++catches;
    ASSERT_GT(i, 0u);
    EXPECT_EQ(s[i - 1].block, s[i].block);
  }
  EXPECT_EQ(catches, 14);
}

TEST_F(CatchScheduleTest, XabCatchTrialsShowTheReferenceAsTheRightCandidate) {
  WriteSet(dir_ / "set", 3);
  protocol::Protocol p = protocol::ReadProtocol(Write("p.toml", CatchProtocol("xab", 2, 2)));
  protocol::ResolvePairs(p);
  const auto s = schedule::MakeSchedule(p, "P01");
  int catches = 0;
  for (const auto& t : s) {
    if (t.catch_kind.empty()) continue;
    ++catches;
    EXPECT_EQ(t.catch_kind, "identical");
    EXPECT_EQ(t.condition_a, protocol::kIdenticalCondition);
    EXPECT_EQ(t.condition_b, "ours");
    const session::ShownMovies shown = session::MoviesOf(p, t);
    const std::string reference = t.expression + "_capture.mp4";
    EXPECT_EQ(shown.reference, reference);
    EXPECT_EQ(t.a_left ? shown.left : shown.right, reference);  // the right answer's side
    EXPECT_EQ(t.a_left ? shown.right : shown.left, t.expression + "_ours.mp4");
  }
  EXPECT_EQ(catches, 4);
}

}  // namespace
}  // namespace facestudy
