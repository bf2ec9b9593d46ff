// Schedules: counterbalanced, shuffled within blocks, the same for the same participant.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "runner/schedule/schedule.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {
namespace fs = std::filesystem;

using test::kProtocol;
using test::ResolvedWithStandIns;
using test::TempDir;

using ScheduleTest = TempDir;

// Every stored schedule was drawn from this seed: it must never change (known answers,
// computed by hand from its definition).
TEST(ParticipantSeed, IsTheSameForEveryStudyEverRun) {
  EXPECT_EQ(schedule::ParticipantSeed(2006, "S01"), 9595067284530391821ull);
  EXPECT_EQ(schedule::ParticipantSeed(7, "P10"), 963219751496115675ull);
}

TEST_F(ScheduleTest, CounterbalancedShuffledAndReproducible) {
  const protocol::Protocol p = ResolvedWithStandIns(Write("p.toml", kProtocol));
  const auto a = schedule::MakeSchedule(p, "P01");
  ASSERT_EQ(a.size(), 24u);
  std::map<std::string, int> left;
  for (int b = 1; b <= 6; ++b) {
    std::map<std::string, int> in_block;
    for (const auto& t : a)
      if (t.block == b) ++in_block[t.expression];
    EXPECT_EQ(in_block.size(), 4u);  // every pair once per block
  }
  for (const auto& t : a) left[t.expression] += t.a_left;
  for (const auto& [e, n] : left) EXPECT_EQ(n, 3) << e;  // A left in exactly 3 of 6 blocks
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].index, static_cast<int>(i) + 1);
  const auto again = schedule::MakeSchedule(p, "P01");
  const auto other = schedule::MakeSchedule(p, "P02");
  bool same = true, differs = false;
  for (size_t i = 0; i < a.size(); ++i) {
    same &= a[i].expression == again[i].expression && a[i].a_left == again[i].a_left;
    differs |= a[i].expression != other[i].expression || a[i].a_left != other[i].a_left;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace facestudy
