// Simulated raters (runner/simulate/rater.h): the scale's thresholds, the P.913 generator
// through a rating design's real schedule, session and store, read back as the ratings
// analysis reads a study: the conditions in the order of their qualities, the mixed model
// finding a large difference, the subject model recovering the raters' biases, a MUSHRA
// trial's every hidden clip named, the same seed the same data, and bad qualities refused.
#include "runner/simulate/rater.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>

#include "analysis/study/rating_screening.h"
#include "analysis/study/rating_subjects.h"
#include "analysis/study/ratings.h"
#include "facestudy/common/input_error.h"
#include "runner/export/analysis_tables.h"
#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"
#include "runner/simulate/observer_file.h"
#include "runner/store/record_study.h"
#include "runner/store/study_store.h"
#include "tests/runner/temp_dir.h"

namespace facestudy::simulate {
namespace {

class Raters : public test::TempDir {
 protected:
  // A protocol of two blocks with the [design] keys `design`, its set at dir_/set.
  protocol::Protocol Resolved(const std::string& design, int blocks = 2) {
    protocol::Protocol p = protocol::ReadProtocol(Write(
        "p.toml", "[study]\nname = \"r\"\nstimuli = \"set\"\nblocks = " + std::to_string(blocks) +
                      "\nseed = 5\n\n[design]\n" + design));
    protocol::ResolvePairs(p);
    return p;
  }
};

TEST(RatingOnScale, ACategoricalScaleTakesTheNearestPointAndASliderItsRange) {
  protocol::Scale acr;
  acr.kind = "categories", acr.lowest = 1, acr.points = 5;
  EXPECT_EQ(RatingOnScale(acr, 0.0), 1);
  EXPECT_EQ(RatingOnScale(acr, 0.124), 1);  // 1.496: below the threshold 1.5
  EXPECT_EQ(RatingOnScale(acr, 0.126), 2);
  EXPECT_EQ(RatingOnScale(acr, 0.5), 3);
  EXPECT_EQ(RatingOnScale(acr, 1.7), 5);  // the ends are open
  EXPECT_EQ(RatingOnScale(acr, -3), 1);
  protocol::Scale slider;
  slider.kind = "slider", slider.min = 0, slider.max = 100;
  EXPECT_DOUBLE_EQ(RatingOnScale(slider, 0.7345), 73.5);
  EXPECT_EQ(RatingOnScale(slider, 1.2), 100);
  EXPECT_EQ(RatingOnScale(slider, -0.2), 0);
}

TEST(DrawRater, TheSameIndexGivesTheSameRaterAndTheBiasesSpreadAsDeclared) {
  RaterModel m;
  m.bias_sd = 0.1;
  EXPECT_EQ(DrawRater(m, 7, 3).bias, DrawRater(m, 7, 3).bias);
  EXPECT_NE(DrawRater(m, 7, 3).bias, DrawRater(m, 8, 3).bias);
  double s = 0, s2 = 0;
  constexpr int kN = 4000;
  for (int i = 1; i <= kN; ++i) {
    const double b = DrawRater(m, 1, i).bias;
    s += b, s2 += b * b;
  }
  EXPECT_NEAR(std::sqrt(s2 / kN - (s / kN) * (s / kN)), 0.1, 0.005);
}

TEST_F(Raters, AnAcrStudyRanksItsConditionsByQualityAndTheModelFindsTheDifference) {
  test::WriteStandInSet(dir_ / "set", {"base", "ours", "poor"}, 3);
  const protocol::Protocol p = Resolved("kind = \"acr\"\n");
  RaterModel m = WithQualities({"ours=0.8", "poor=0.25"}, p, {});
  store::StudyStore s(dir_ / "study");
  store::RecordStudy(s, p);
  const RatingSimulationSummary r = SimulateRatings(p, s, 24, 11, m, ObserverModel{});
  EXPECT_EQ(r.participants, 24);
  EXPECT_EQ(r.trials, 24 * 3 * 3 * 2);  // items x conditions x blocks
  EXPECT_EQ(r.ratings, r.trials);
  EXPECT_NE(r.BriefReport().find("SIMULATED raters (not real data): 24 new"), std::string::npos);
  const study::RatingsTable t = exporting::RatingsTableOf(dir_ / "study");
  ASSERT_EQ(t.ratings.size(), static_cast<size_t>(r.ratings));
  std::map<std::string, double> mos;
  for (const study::Mos& x : study::MeanOpinionScores(t))
    if (x.item.empty()) mos[x.condition] = x.mean;
  // 1 + 4 q: 4.2, 3, 2 before the item offsets and the clamping at the ends.
  EXPECT_NEAR(mos["ours"], 4.2, 0.3);
  EXPECT_NEAR(mos["base"], 3.0, 0.3);
  EXPECT_NEAR(mos["poor"], 2.0, 0.3);
  const std::vector<study::RatingsModel> fit = study::FitRatingModels(t);
  ASSERT_EQ(fit.size(), 1u);
  ASSERT_TRUE(fit[0].fitted);
  ASSERT_FALSE(fit[0].linear);  // whole points: the ordinal model
  for (Eigen::Index j = 0; j < fit[0].fit.beta.size(); ++j) {
    const std::string& c = fit[0].fit.names[static_cast<size_t>(j)];
    EXPECT_LT(fit[0].fit.p[j], 1e-6) << c;
    EXPECT_EQ(fit[0].fit.beta[j] > 0, c == "ours") << c;
  }
}

TEST_F(Raters, TheSameSeedGivesTheSameRatingsAndAnotherSeedOthers) {
  test::WriteStandInSet(dir_ / "set", {"base", "ours"}, 2);
  const protocol::Protocol p = Resolved("kind = \"acr\"\n");
  auto ratings = [&](const std::string& name, uint64_t seed) {
    store::StudyStore s(dir_ / name);
    store::RecordStudy(s, p);
    SimulateRatings(p, s, 5, seed, {}, ObserverModel{});
    std::vector<double> v;
    for (const study::Rating& x : exporting::RatingsTableOf(dir_ / name).ratings)
      v.push_back(x.value);
    return v;
  };
  EXPECT_EQ(ratings("a", 3), ratings("b", 3));
  EXPECT_NE(ratings("a2", 3), ratings("c", 4));
}

TEST_F(Raters, TheSubjectModelRecoversTheSimulatedBiasesOnASlider) {
  test::WriteStandInSet(dir_ / "set", {"base", "ours", "poor"}, 6);
  const protocol::Protocol p = Resolved(
      "kind = \"acr\"\n[[design.question]]\nid = \"q\"\nprompt = \"How good?\"\nscale = "
      "\"slider\"\n");
  RaterModel m = WithQualities({"ours=0.7", "poor=0.3"}, p, {});
  m.bias_sd = 0.1, m.inconsistency = 0.08;
  store::StudyStore s(dir_ / "study");
  store::RecordStudy(s, p);
  constexpr int kN = 16;
  SimulateRatings(p, s, kN, 21, m, ObserverModel{});
  const std::vector<study::SubjectModelResult> r =
      study::FitSubjectModels(exporting::RatingsTableOf(dir_ / "study"));
  ASSERT_EQ(r.size(), 1u);
  ASSERT_TRUE(r[0].fitted) << r[0].not_fitted;
  ASSERT_EQ(r[0].participants.size(), static_cast<size_t>(kN));
  // The model's biases sum to 0: compare with the drawn ones less their mean, in slider
  // units (100 a scale).
  std::vector<double> drawn;
  for (int i = 1; i <= kN; ++i) drawn.push_back(100 * DrawRater(m, 21, i).bias);
  double mean = 0;
  for (double d : drawn) mean += d / kN;
  int inside = 0;
  double sxy = 0, sxx = 0, syy = 0;
  for (int i = 0; i < kN; ++i) {
    const stats::Estimate& b = r[0].fit.bias[static_cast<size_t>(i)];
    const double truth = drawn[static_cast<size_t>(i)] - mean;
    EXPECT_NEAR(b.value, truth, 4 * b.se) << r[0].participants[i];
    inside += b.ci_low <= truth && truth <= b.ci_high;
    sxy += b.value * truth, sxx += b.value * b.value, syy += truth * truth;
  }
  std::printf(
      "biases: correlation %.3f with the drawn ones, %d of %d inside their 95 %% "
      "intervals\n",
      sxy / std::sqrt(sxx * syy), inside, kN);
  EXPECT_GT(sxy / std::sqrt(sxx * syy), 0.95);
  EXPECT_GE(inside, kN - 3);  // 95 % intervals: most hold the true bias
}

TEST_F(Raters, AMushraTrialRatesEveryHiddenClipTheReferenceHighAndTheAnchorLow) {
  test::WriteStandInSet(dir_ / "set", {"ref", "ours", "base"}, 2);
  const protocol::Protocol p = Resolved("kind = \"mushra\"\nreference = \"ref\"\n");
  store::StudyStore s(dir_ / "study");
  store::RecordStudy(s, p);
  RaterModel m;
  m.inconsistency = 0.05;  // little noise: the clips' places and means, not the spread
  const RatingSimulationSummary r = SimulateRatings(p, s, 6, 2, m, ObserverModel{});
  EXPECT_EQ(r.trials, 6 * 2 * 2);      // one trial an item a block
  EXPECT_EQ(r.ratings, r.trials * 4);  // ours, base, the hidden reference, one anchor
  std::map<std::string, std::vector<int>> positions;
  for (const store::TrialRecord& t : s.Trials())
    for (const store::RatingRecord& x : t.ratings) {
      positions[x.condition].push_back(x.position);
      EXPECT_EQ(x.plays, 1);
    }
  ASSERT_EQ(positions.size(), 4u);
  for (const auto& [c, at] : positions) {
    EXPECT_EQ(at.size(), static_cast<size_t>(r.trials)) << c;
    EXPECT_GT(std::set<int>(at.begin(), at.end()).size(), 1u) << c << ": shown at one place only";
  }
  std::map<std::string, double> mos;
  for (const study::Mos& x : study::MeanOpinionScores(exporting::RatingsTableOf(dir_ / "study")))
    if (x.item.empty()) mos[x.condition] = x.mean;
  // Differences, which the raters' biases and the items' offsets leave alone (the
  // reference's mean is held below its quality by the slider's end at 100).
  EXPECT_GT(mos["ref"], 85);
  EXPECT_NEAR(mos["ours"] - mos["anchor_quarter_resolution"],
              100 * (kDefaultQuality - kAnchorQuality), 5);
  EXPECT_NEAR(mos["ours"], mos["base"], 5);
}

// The simulator's inattentive raters (uniform over the scale) are what BT.500's screening
// exists to find: it rejects them and keeps the attentive ones.
TEST_F(Raters, BT500ScreeningRejectsTheInattentiveRatersAndFewOthers) {
  test::WriteStandInSet(dir_ / "set", {"base", "ours", "poor"}, 12);
  const protocol::Protocol p = Resolved("kind = \"acr\"\n", 1);  // repeats would be averaged
  const RaterModel m = WithQualities({"ours=0.75", "poor=0.25"}, p, {});
  store::StudyStore s(dir_ / "study");
  store::RecordStudy(s, p);
  constexpr int kN = 30;
  const RatingSimulationSummary r = SimulateRatings(p, s, kN, 8, m, ObserverModel{}, 0.1);
  ASSERT_EQ(r.inattentive, 3);
  std::set<std::string> careless;
  for (const auto& id : nlohmann::json::parse(s.StudyValue("simulated_inattentive")))
    careless.insert(id.get<std::string>());
  int caught = 0, others = 0;
  for (const study::ObserverScreening& o :
       study::ScreenObserversBt500(exporting::RatingsTableOf(dir_ / "study")))
    if (o.rejected) (careless.count(o.participant) ? caught : others) += 1;
  // BT.500's 2-sd limit leaves about 5 % of an attentive rater's scores outside: a few of
  // them pass its 5 % bound by chance.
  std::printf("BT.500 rejects %d of the 3 inattentive raters and %d of the %d others\n", caught,
              others, kN - 3);
  EXPECT_EQ(caught, 3);
  EXPECT_LE(others, 3);
}

TEST_F(Raters, AQualityThatIsNoFractionOrNamesNoRatedConditionOrQuestionIsRefused) {
  test::WriteStandInSet(dir_ / "set", {"base", "ours"}, 2);
  const protocol::Protocol p = Resolved("kind = \"acr\"\n");
  auto message = [&](const std::string& item) {
    try {
      WithQualities({item}, p, {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("ours").find("is not NAME=Q"), std::string::npos);
  EXPECT_NE(message("ours=high").find("is not NAME=Q"), std::string::npos);
  EXPECT_NE(message("ours=1.5").find("fraction of the scale, 0 to 1"), std::string::npos);
  EXPECT_NE(message("theirs=0.5").find("'theirs' is no condition the design rates"),
            std::string::npos);
  EXPECT_NE(message("looks:ours=0.5").find("'looks' is no question"), std::string::npos);
  EXPECT_EQ(message("quality:ours=0.5"), "accepted");
  RaterModel m;
  m.quality["theirs"] = 0.4;
  EXPECT_THROW(CheckQualities(m, p, "obs.toml"), InputError);
}

TEST_F(Raters, TheObserverFilesRaterTableIsReadBackAsWrittenAndABadOneNamesItsLine) {
  ObserverModel m;
  m.rater.bias_sd = 0.2, m.rater.item_sd = 0;
  m.rater.quality["ours"] = 0.8;
  m.rater.question_quality["realism"]["ours"] = 0.6;
  WriteObserverModel(m, dir_ / "obs.toml");
  const ObserverModel back = ReadObserverModel(dir_ / "obs.toml");
  EXPECT_EQ(back.rater.bias_sd, 0.2);
  EXPECT_EQ(back.rater.item_sd, 0);
  EXPECT_EQ(back.rater.quality, m.rater.quality);
  EXPECT_EQ(back.rater.question_quality, m.rater.question_quality);
  WriteObserverModel(ObserverModel{}, dir_ / "plain.toml");  // the built-in raters: no table
  EXPECT_FALSE(ReadObserverModel(dir_ / "plain.toml").rater.Differs());
  auto message = [&](const std::string& text) {
    try {
      ReadObserverModel(Write("bad.toml", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("[rater]\nbias = 0.1\n").find("bad.toml:2: unknown key 'bias' in [rater]"),
            std::string::npos)
      << message("[rater]\nbias = 0.1\n");
  EXPECT_NE(message("[rater]\nitem_sd = -1\n").find(":2:"), std::string::npos);
  EXPECT_NE(message("[rater.quality]\nours = 2\n").find("from 0 to 1"), std::string::npos);
}

}  // namespace
}  // namespace facestudy::simulate
