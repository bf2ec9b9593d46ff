// Inattentive simulated participants: round(fraction x count) of them, the same for the
// same seed, other ones for another seed; their answers at random (half left, whatever
// the pair) and fast (median 0.35 s, never under 0.15 s), the same trial the same answer;
// a simulation with them records who they are and leaves everyone else's data as it was.
#include "runner/simulate/inattentive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "runner/store/record_study.h"
#include "runner/store/study_store.h"
#include "tests/runner/temp_dir.h"

namespace facestudy::simulate {
namespace {

TEST(InattentiveParticipants, AreTheRoundedFractionChosenByTheSeed) {
  const std::vector<int> a = InattentiveParticipants(40, 0.1, 7);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_EQ(std::adjacent_find(a.begin(), a.end()), a.end());  // four different ones
  for (int i : a) EXPECT_TRUE(i >= 1 && i <= 40) << i;
  EXPECT_EQ(InattentiveParticipants(40, 0.1, 7), a);
  int differ = 0;
  for (uint64_t seed = 8; seed < 18; ++seed) differ += InattentiveParticipants(40, 0.1, seed) != a;
  EXPECT_GE(differ, 9);
  EXPECT_EQ(InattentiveParticipants(5, 0.5, 1).size(), 3u);   // 2.5 rounds up
  EXPECT_EQ(InattentiveParticipants(5, 0.25, 1).size(), 1u);  // 1.25 rounds down
  EXPECT_TRUE(InattentiveParticipants(40, 0, 7).empty());
  EXPECT_EQ(InattentiveParticipants(3, 1, 7), (std::vector<int>{1, 2, 3}));
  EXPECT_THROW(InattentiveParticipants(40, 1.5, 7), std::invalid_argument);
  EXPECT_EQ(InattentiveIdsJson({3, 17}, 40), R"(["S03","S17"])");
  EXPECT_EQ(InattentiveIdsJson({}, 40), "[]");
}

// Over 20,000 trials: left in 50 % (+- 1 %), the median rt 0.35 s (+- 0.01), none under
// 0.15 s, and nearly all under 0.6 s (exp(0.3 x 1.83) x 0.35).
TEST(InattentiveParticipants, AnswerAtRandomAndFast) {
  int left = 0, under_06 = 0;
  std::vector<double> rt;
  for (int index = 1; index <= 100; ++index)
    for (int trial = 1; trial <= 200; ++trial) {
      const SimulatedResponse r = DrawInattentiveResponse(5, index, trial);
      left += r.left, under_06 += r.rt_s < 0.6;
      rt.push_back(r.rt_s);
      EXPECT_GE(r.rt_s, kInattentiveRtFloorS);
    }
  const double n = static_cast<double>(rt.size());
  EXPECT_NEAR(left / n, 0.5, 0.01);
  std::nth_element(rt.begin(), rt.begin() + rt.size() / 2, rt.end());
  EXPECT_NEAR(rt[rt.size() / 2], kInattentiveRtMedianS, 0.01);
  EXPECT_GT(under_06 / n, 0.95);
  const SimulatedResponse again = DrawInattentiveResponse(5, 3, 9);
  EXPECT_EQ(again.left, DrawInattentiveResponse(5, 3, 9).left);
  EXPECT_EQ(again.rt_s, DrawInattentiveResponse(5, 3, 9).rt_s);
}

using InattentiveSimulation = test::TempDir;

TEST_F(InattentiveSimulation, RecordsWhoAndLeavesTheOthersAsTheyWere) {
  test::WriteStandInSet(dir_ / "set", {"A", "B"}, 4);
  protocol::Protocol p = protocol::ReadProtocol(Write("p.toml", R"([study]
name = "careless"
stimuli = "set"
blocks = 2
seed = 4

[pairs]
from_manifest = true
)"));
  protocol::ResolvePairs(p);
  store::StudyStore plain(dir_ / "plain"), careless(dir_ / "careless");
  store::RecordStudy(plain, p), store::RecordStudy(careless, p);
  const SimulationSummary s0 = Simulate(p, plain, 10, 3);
  const SimulationSummary s1 = Simulate(p, careless, 10, 3, {}, 0.2);
  EXPECT_EQ(s0.inattentive, 0);
  EXPECT_EQ(s1.inattentive, 2);
  EXPECT_EQ(s0.BriefReport().find("inattentive"), std::string::npos);
  EXPECT_NE(s1.BriefReport().find("10 new (2 inattentive: at random and fast), "),
            std::string::npos)
      << s1.BriefReport();
  EXPECT_EQ(plain.StudyValue("simulated_inattentive"), "");
  const std::vector<int> who = InattentiveParticipants(10, 0.2, 3);
  EXPECT_EQ(careless.StudyValue("simulated_inattentive"), InattentiveIdsJson(who, 10));
  const auto a = plain.Trials(), b = careless.Trials();
  ASSERT_EQ(a.size(), b.size());
  int same = 0, fast = 0, inattentive_trials = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    const int index = std::stoi(a[k].participant.substr(1));
    if (std::binary_search(who.begin(), who.end(), index)) {
      ++inattentive_trials, fast += b[k].rt_s < 0.6;
      continue;
    }
    same += a[k].response_left == b[k].response_left && a[k].rt_s == b[k].rt_s;
  }
  EXPECT_EQ(same, static_cast<int>(a.size()) - inattentive_trials);
  EXPECT_EQ(inattentive_trials, 2 * 8);  // 4 items x 2 blocks each
  EXPECT_GE(fast, inattentive_trials - 2);
}

}  // namespace
}  // namespace facestudy::simulate
