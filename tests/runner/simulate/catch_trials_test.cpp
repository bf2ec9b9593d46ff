// Catch trials from the protocol to the analysis: a study with [catch] per_block = 2 and
// the rule catch_correct_below = 0.8, 40 simulated participants of whom 10 % answer at
// random and fast, through the real schedule, store, export tables and analysis. Every
// catch trial is stored; attentive participants answer them right at about 1 - lapse/2,
// the inattentive at about a half; the rule excludes the inattentive and keeps the others
// (the shares are printed for the record); and the analysis holds no catch trial.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "analysis/study/exclusions.h"
#include "analysis/study/study_analysis.h"
#include "runner/export/study_export.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"
#include "runner/store/record_study.h"
#include "runner/store/study_store.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {

namespace fs = std::filesystem;
using CatchTrials = test::TempDir;

// Three conditions x 2 items: 6 trials of the design and 2 catch trials a block, 6 blocks:
// 36 trials of the design and 12 catch trials a participant.
constexpr const char* kProtocol = R"([study]
name = "catchy"
stimuli = "set"
blocks = 6
seed = 4

[design]
kind = "pairs"
pairs = "all"

[catch]
per_block = 2

[exclusion]
catch_correct_below = 0.8
)";

constexpr int kParticipants = 40, kCatchEach = 12, kDesignEach = 36;

// The ids of the simulation's inattentive participants, as the store records them.
std::set<std::string> Inattentive(const store::StudyStore& s) {
  std::set<std::string> out;
  for (const auto& id : nlohmann::json::parse(s.StudyValue("simulated_inattentive")))
    out.insert(id.get<std::string>());
  return out;
}

TEST_F(CatchTrials, TheRuleExcludesTheInattentiveAndTheAnalysisHoldsNoCatchTrial) {
  test::WriteStandInSet(dir_ / "set", {"ours", "A", "B"}, 2);
  protocol::Protocol p = protocol::ReadProtocol(Write("catchy.toml", kProtocol));
  protocol::ResolvePairs(p);
  ASSERT_EQ(p.catch_pairs.size(), 2u);
  ASSERT_EQ(p.analysis.exclusions.size(), 1u);
  constexpr int kSeeds = 5;
  int careless_n = 0, careless_out = 0, others_n = 0, others_out = 0;
  int careless_right = 0, careless_catches = 0, others_right = 0, others_catches = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    store::StudyStore s(dir_ / ("study" + std::to_string(seed)));
    store::RecordStudy(s, p);
    const simulate::SimulationSummary sum =
        simulate::Simulate(p, s, kParticipants, static_cast<uint64_t>(seed), {}, 0.1);
    ASSERT_EQ(sum.inattentive, 4);
    ASSERT_EQ(sum.trials, kParticipants * (kCatchEach + kDesignEach));
    const std::set<std::string> careless = Inattentive(s);
    // Every catch trial stored, as planned: its kind, its item's first condition against
    // its frozen copy.
    std::map<std::string, int> stored;
    for (const store::TrialRecord& t : s.Trials()) {
      if (t.catch_kind.empty()) continue;
      ++stored[t.participant];
      EXPECT_EQ(t.catch_kind, "frozen");
      EXPECT_EQ(t.condition_a, "ours");
      EXPECT_EQ(t.condition_b, "frozen");
      const bool at_random = careless.count(t.participant) > 0;
      (at_random ? careless_right : others_right) += t.chose_a;
      ++(at_random ? careless_catches : others_catches);
    }
    ASSERT_EQ(stored.size(), static_cast<size_t>(kParticipants));
    for (const auto& [id, n] : stored) EXPECT_EQ(n, kCatchEach) << id;

    study::StudyTables tables = exporting::StudyTablesFrom(s);
    ASSERT_EQ(tables.plan.exclusions.size(), 1u) << "the recorded plan lost its rule";
    const study::ExclusionResult r = study::ApplyExclusions(tables, tables.plan.exclusions);
    ASSERT_EQ(r.participants_before, kParticipants);
    EXPECT_EQ(r.catch_trials, kParticipants * kCatchEach);
    const std::set<std::string> excluded(r.excluded.begin(), r.excluded.end());
    for (int i = 1; i <= kParticipants; ++i) {
      const std::string id = simulate::SimulatedParticipantId(i, kParticipants);
      const bool out = excluded.count(id) > 0;
      if (careless.count(id))
        ++careless_n, careless_out += out;
      else
        ++others_n, others_out += out;
    }
    for (const study::Exclusion& x : r.exclusions) {
      EXPECT_EQ(x.rule, "catch_correct_below");
      EXPECT_LT(x.value, 0.8);
      EXPECT_DOUBLE_EQ(x.bound, 0.8);
    }
    if (seed > 1) continue;
    // The analysis: catch trials counted and left out, the pairs the design's alone.
    study::StudyAnalysisOptions o;
    o.mixed_model = false;
    const study::StudyResults R = study::AnalyzeStudy(tables, o);
    ASSERT_TRUE(R.exclusion);
    EXPECT_EQ(R.exclusion->catch_trials, kParticipants * kCatchEach);
    EXPECT_EQ(R.exclusion->participants_after, kParticipants - static_cast<int>(excluded.size()));
    ASSERT_EQ(R.pairs.pairs.size(), 3u);
    int analysed = 0;
    for (const study::PairResult& pr : R.pairs.pairs) {
      for (const std::string& c : {pr.first, pr.second})
        EXPECT_TRUE(c == "ours" || c == "A" || c == "B") << c;
      analysed += pr.overall.trials;
    }
    EXPECT_EQ(analysed, R.exclusion->participants_after * kDesignEach);
  }
  const double caught = 100.0 * careless_out / careless_n, lost = 100.0 * others_out / others_n;
  const double careless_share = static_cast<double>(careless_right) / careless_catches;
  const double others_share = static_cast<double>(others_right) / others_catches;
  std::printf(
      "catch trials over %d seeds of %d participants: inattentive excluded %d of %d (%.1f %%), "
      "others %d of %d (%.1f %%); catch trials right: attentive %.3f (1 - lapse/2 = 0.98), "
      "inattentive %.3f\n",
      kSeeds, kParticipants, careless_out, careless_n, caught, others_out, others_n, lost,
      others_share, careless_share);
  EXPECT_EQ(careless_n, kSeeds * 4);
  EXPECT_GE(caught, 90.0);
  EXPECT_LE(lost, 3.0);
  EXPECT_GT(others_share, 0.965);
  EXPECT_LT(others_share, 0.995);
  EXPECT_GT(careless_share, 0.35);
  EXPECT_LT(careless_share, 0.65);
}

// An attentive observer's catch trials follow the model's lapse, whatever its worths: a
// lapse of 0.3 answers them right at 0.85, and every further question of the design too.
TEST_F(CatchTrials, AttentiveObserversMissOnlyByLapses) {
  test::WriteStandInSet(dir_ / "set", {"ours", "A"}, 3);
  protocol::Protocol p = protocol::ReadProtocol(Write(
      "p.toml",
      "[study]\nname = \"lapse\"\nstimuli = \"set\"\nblocks = 4\nseed = 2\n\n[design]\n"
      "kind = \"pairs\"\n\n[[design.question]]\nid = \"lipsync\"\nprompt = \"Lip sync?\"\n\n"
      "[[design.question]]\nid = \"realism\"\nprompt = \"Realism?\"\n\n[catch]\nper_block = 3\n"));
  protocol::ResolvePairs(p);
  simulate::ObserverModel m;
  m.lapse = 0.3;
  m.worth = {{"ours", -2.0}};  // the design's answers lean away from ours; catch trials not
  store::StudyStore s(dir_ / "study");
  store::RecordStudy(s, p);
  simulate::Simulate(p, s, 60, 7, m);
  int right = 0, catches = 0, further_right = 0, further = 0, design_ours = 0, design = 0;
  for (const store::TrialRecord& t : s.Trials()) {
    if (t.catch_kind.empty()) {
      design_ours += t.chose_a, ++design;
      continue;
    }
    right += t.chose_a, ++catches;
    ASSERT_EQ(t.further.size(), 1u);
    EXPECT_EQ(t.further[0].question, "realism");
    further_right += t.further[0].chose_a, ++further;
  }
  ASSERT_EQ(catches, 60 * 4 * 3);
  // 720 catch trials: SD of the share about 0.013.
  EXPECT_NEAR(static_cast<double>(right) / catches, 0.85, 0.05);
  EXPECT_NEAR(static_cast<double>(further_right) / further, 0.85, 0.05);
  EXPECT_LT(static_cast<double>(design_ours) / design, 0.35);  // the worth did apply there
}

}  // namespace
}  // namespace facestudy
