// Issue 34's acceptance of several questions per trial: a study of four conditions, every
// pair, two questions with their own simulated worths, 12 items, 40 simulated
// participants, through the real schedule, store and analysis. Over 20 seeds the exact
// 95 % intervals of every pair's share (per item and over items, per question) hold the
// simulated share in 90-99 % of the cells, each question's ranking is the simulated one,
// and its report has no word of the paper. The coverage is printed for the record.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "analysis/report/study_report.h"
#include "analysis/study/study_analysis.h"
#include "facestudy/common/input_error.h"
#include "runner/export/study_export.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"
#include "runner/store/record_study.h"
#include "runner/store/study_store.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {

namespace fs = std::filesystem;
using QuestionCoverage = test::TempDir;

const std::vector<std::string> kConditions = {"ours", "baseline", "lowres", "other"};
// Log-odds worths per question, 0.5 apart: the two questions rank the conditions apart.
const std::map<std::string, std::map<std::string, double>> kWorth = {
    {"lipsync", {{"ours", 1.0}, {"baseline", 0.5}, {"lowres", 0.0}, {"other", -0.5}}},
    {"realism", {{"baseline", 1.0}, {"ours", 0.5}, {"other", 0.0}, {"lowres", -0.5}}}};

constexpr const char* kProtocol = R"([study]
name = "lipsync"
blocks = 2
seed = 34

[design]
kind = "pairs"
pairs = "all"

[[design.question]]
id = "lipsync"
prompt = "Which has better lip sync?"

[[design.question]]
id = "realism"
prompt = "Which looks more realistic?"

[display]
refresh_hz = 60
movie_fps = 30

[[questionnaire]]
id = "familiarity"
prompt = "Familiarity with animation"
type = "scale"
minimum = 1
maximum = 7
)";

// The simulated share of trials choosing `first` over `second`: the observer's
// P(first) = lapse/2 + (1 - lapse) logistic(w1 - w2 + bias), turned into a key by the
// side bias and averaged over both sides (each pair shows each side in half the blocks)
// and over the participants' biases (normal, by the midpoint rule over +-6 SD).
double SimulatedShare(const simulate::ObserverModel& m, double difference) {
  constexpr int kSteps = 241;
  double sum = 0, weights = 0;
  for (int i = 0; i < kSteps; ++i)
    for (int j = 0; j < kSteps; ++j) {
      const double zb = -6 + 12.0 * (i + 0.5) / kSteps, zs = -6 + 12.0 * (j + 0.5) / kSteps;
      const double w = std::exp(-0.5 * (zb * zb + zs * zs));
      const double pa =
          m.lapse / 2 + (1 - m.lapse) / (1 + std::exp(-(difference + m.bias_sd * zb)));
      auto press_left = [&](double p) {
        return 1 / (1 + std::exp(-(std::log(p / (1 - p)) + m.side_sd * zs)));
      };
      sum += w * 0.5 * (press_left(pa) + (1 - press_left(1 - pa)));
      weights += w;
    }
  return sum / weights;
}

TEST_F(QuestionCoverage, IntervalsHoldTheSimulatedSharesAndEachQuestionRanksItsOwnWay) {
  test::WriteStandInSet(dir_ / "set", kConditions, 12);
  protocol::Protocol p = protocol::ReadProtocol(Write("lipsync.toml", kProtocol));
  protocol::ResolvePairs(p, dir_ / "set");
  ASSERT_EQ(p.design.questions.size(), 2u);
  ASSERT_EQ(p.condition_pairs.size(), 6u);
  simulate::ObserverModel model;
  model.question_worth = kWorth;
  std::map<std::string, double> share;  // "question first second" -> simulated share
  for (const auto& [q, w] : kWorth)
    for (const auto& [a, b] : p.condition_pairs)
      share[q + " " + a + " " + b] = SimulatedShare(model, w.at(a) - w.at(b));
  int cells = 0, held = 0, rankings_right = 0;
  constexpr int kSeeds = 20;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    store::StudyStore s(dir_ / ("study" + std::to_string(seed)));
    store::RecordStudy(s, p);
    simulate::Simulate(p, s, 40, static_cast<uint64_t>(seed), model);
    const study::StudyResults r = study::AnalyzeStudy(exporting::StudyTablesFrom(s));
    ASSERT_EQ(r.questions.size(), 2u);
    for (const study::QuestionResult& q : r.questions) {
      ASSERT_EQ(q.pairs.pairs.size(), 6u) << q.id;
      for (const study::PairResult& pr : q.pairs.pairs) {
        // The analysis orders a pair by its conditions' order; the share is of its first.
        const auto it = share.find(q.id + " " + pr.first + " " + pr.second);
        const auto back = share.find(q.id + " " + pr.second + " " + pr.first);
        ASSERT_TRUE(it != share.end() || back != share.end()) << q.id << " " << pr.first;
        const double simulated = it != share.end() ? it->second : 1 - back->second;
        std::vector<const study::PairCell*> all{&pr.overall};
        for (const auto& c : pr.items) all.push_back(&c);
        EXPECT_EQ(all.size(), 13u);
        for (const study::PairCell* c : all)
          ++cells, held += c->interval.low <= simulated && simulated <= c->interval.high;
      }
      ASSERT_TRUE(q.ranking);
      const auto& bt = q.ranking->bradley_terry;
      std::vector<std::string> order = q.ranking->conditions;
      std::vector<std::string> truth = order;
      auto worth_of = [&](const std::string& c) {
        const size_t k = std::find(q.ranking->conditions.begin(), q.ranking->conditions.end(), c) -
                         q.ranking->conditions.begin();
        return bt.log_worth[static_cast<Eigen::Index>(k)];
      };
      std::sort(order.begin(), order.end(),
                [&](const auto& a, const auto& b) { return worth_of(a) > worth_of(b); });
      std::sort(truth.begin(), truth.end(), [&](const auto& a, const auto& b) {
        return kWorth.at(q.id).at(a) > kWorth.at(q.id).at(b);
      });
      rankings_right += order == truth;
    }
    if (seed == 1) {  // the report of the lab's study, as people read it
      report::WriteStudyReport(r, dir_ / "report");
      std::ifstream in(dir_ / "report" / "report.md");
      const std::string md((std::istreambuf_iterator<char>(in)), {});
      EXPECT_EQ(md.rfind("# lipsync\n", 0), 0u);
      EXPECT_NE(md.find("The study's answer, question by question"), std::string::npos);
      EXPECT_NE(md.find("Question realism: Which looks more realistic?"), std::string::npos);
      for (const char* paper : {"technique A", "Curio", "male", "games", "graphics", "Figure 5"})
        EXPECT_EQ(md.find(paper), std::string::npos) << paper;
      EXPECT_TRUE(fs::exists(dir_ / "report" / "pairs_realism.csv"));
    }
  }
  const double coverage = 100.0 * held / cells;
  std::printf(
      "[ coverage ] %d of %d cells (%.1f %%) hold the simulated share; rankings right "
      "%d of %d\n",
      held, cells, coverage, rankings_right, 2 * kSeeds);
  RecordProperty("coverage_percent", std::to_string(coverage));
  EXPECT_EQ(cells, kSeeds * 2 * 6 * 13);
  EXPECT_GE(coverage, 90.0);
  EXPECT_LE(coverage, 99.0);
  EXPECT_EQ(rankings_right, 2 * kSeeds);
}

// A worth for one question goes to that question only; one naming no question is refused.
TEST_F(QuestionCoverage, WorthsTakeAQuestion) {
  test::WriteStandInSet(dir_ / "set", kConditions, 2);
  protocol::Protocol p = protocol::ReadProtocol(Write("lipsync.toml", kProtocol));
  protocol::ResolvePairs(p, dir_ / "set");
  const simulate::ObserverModel m =
      simulate::WithWorths({"lipsync:ours=0.8", "baseline=0.2"}, p, simulate::ObserverModel{});
  EXPECT_EQ(m.worth.at("baseline"), 0.2);
  EXPECT_EQ(m.question_worth.at("lipsync").at("ours"), 0.8);
  EXPECT_EQ(simulate::ForQuestion(m, "lipsync").worth.at("ours"), 0.8);
  EXPECT_EQ(simulate::ForQuestion(m, "realism").worth.count("ours"), 0u);
  try {
    simulate::WithWorths({"timing:ours=1"}, p, {});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "'timing' is no question of the design (its questions: lipsync, realism)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace facestudy
