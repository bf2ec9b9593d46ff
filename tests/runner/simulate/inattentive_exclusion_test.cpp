// The acceptance test of issue 34's exclusions: three_way.toml's declared [exclusion]
// rules over 20 seeds of 40 simulated participants, 10 % of them inattentive (at random
// and fast), through the real schedule and store: at least 95 % of the inattentive are
// excluded and at most 5 % of the others. The two shares are printed for the record.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "analysis/study/exclusions.h"
#include "runner/export/study_export.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"
#include "runner/store/record_study.h"
#include "runner/store/study_store.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {

namespace fs = std::filesystem;
using InattentiveExclusion = test::TempDir;

TEST_F(InattentiveExclusion, TheSampleProtocolsRulesFindTheInattentive) {
  const fs::path file = fs::path(FACESTUDY_SOURCE_DIR) / "protocols" / "three_way.toml";
  protocol::Protocol p = protocol::ReadProtocol(file);
  ASSERT_FALSE(p.analysis.exclusions.empty()) << "three_way.toml declares no [exclusion]";
  // The demo's twelve items in A, B and A-raw, as stand-ins (3 s each; nothing is played).
  test::WriteStandInSet(dir_ / "set", {"A", "B", "A-raw"}, 12);
  protocol::ResolvePairs(p, dir_ / "set");
  constexpr int kSeeds = 20, kParticipants = 40;
  constexpr double kFraction = 0.1;
  int inattentive = 0, inattentive_excluded = 0, others = 0, others_excluded = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    store::StudyStore s(dir_ / ("study" + std::to_string(seed)));
    store::RecordStudy(s, p);
    const simulate::SimulationSummary sum =
        simulate::Simulate(p, s, kParticipants, static_cast<uint64_t>(seed), {}, kFraction);
    ASSERT_EQ(sum.inattentive, 4);
    std::set<std::string> careless;
    for (const auto& id : nlohmann::json::parse(s.StudyValue("simulated_inattentive")))
      careless.insert(id.get<std::string>());
    ASSERT_EQ(careless.size(), 4u);
    const study::ExclusionResult r =
        study::ApplyExclusions(exporting::StudyTablesFrom(s), p.analysis.exclusions);
    ASSERT_EQ(r.participants_before, kParticipants);
    const std::set<std::string> excluded(r.excluded.begin(), r.excluded.end());
    for (int i = 1; i <= kParticipants; ++i) {
      const std::string id = simulate::SimulatedParticipantId(i, kParticipants);
      const bool out = excluded.count(id) > 0;
      if (careless.count(id))
        ++inattentive, inattentive_excluded += out;
      else
        ++others, others_excluded += out;
    }
  }
  const double caught = 100.0 * inattentive_excluded / inattentive;
  const double wrongly = 100.0 * others_excluded / others;
  std::printf(
      "three_way.toml's rules, %d seeds x %d participants, %g inattentive: %.1f %% of "
      "the %d inattentive excluded, %.1f %% of the %d others\n",
      kSeeds, kParticipants, kFraction, caught, inattentive, wrongly, others);
  RecordProperty("inattentive_excluded_percent", std::to_string(caught));
  RecordProperty("others_excluded_percent", std::to_string(wrongly));
  EXPECT_GE(caught, 95.0);
  EXPECT_LE(wrongly, 5.0);
}

}  // namespace
}  // namespace facestudy
