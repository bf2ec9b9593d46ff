// The analysis of a table of ratings (analysis/study/ratings.h): the mean opinion scores'
// intervals equal R's t.test on each participant's mean (known answers from R 4.2.2), the
// model is the cumulative link mixed model of the ratings' points against the first
// condition, a slider's ratings get the MOS without it, and bad tables are refused at their
// line.
#include "analysis/study/ratings.h"

#include "analysis/report/mos_figure.h"
#include "analysis/study/rating_screening.h"
#include "analysis/study/rating_subjects.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "facestudy/common/input_error.h"
#include "facestudy/common/random.h"
#include "tests/temp_dir.h"

namespace facestudy::study {
namespace {

namespace fs = std::filesystem;

class Ratings_ : public test::TempDir {
 protected:
  RatingsTable Table(const std::string& text) { return ReadRatings(Write("ratings.csv", text)); }
};

// 5 participants x 2 items x 2 conditions on 5 points.
constexpr const char* kAcr =
    "participant,item,condition,rating\n"
    "p1,s1,ours,5\np1,s1,base,3\np1,s2,ours,4\np1,s2,base,2\n"
    "p2,s1,ours,4\np2,s1,base,4\np2,s2,ours,5\np2,s2,base,3\n"
    "p3,s1,ours,3\np3,s1,base,2\np3,s2,ours,4\np3,s2,base,1\n"
    "p4,s1,ours,5\np4,s1,base,4\np4,s2,ours,5\np4,s2,base,3\n"
    "p5,s1,ours,2\np5,s1,base,2\np5,s2,ours,3\np5,s2,base,3\n";

TEST_F(Ratings_, MosIntervalsEqualRsTTestOnTheParticipantsMeans) {
  const RatingsTable t = Table(kAcr);
  EXPECT_EQ(t.conditions, (std::vector<std::string>{"ours", "base"}));
  const std::vector<Mos> mos = MeanOpinionScores(t);
  // R: t.test(aggregate(rating ~ participant, d[d$condition == c, ], mean)$rating)
  const struct {
    const char *condition, *item;
    double mean, low, high;
  } r[] = {{"ours", "", 4, 2.7583360017962359, 5.2416639982037649},
           {"base", "", 2.7, 1.6611493663164327, 3.7388506336835681},
           {"ours", "s2", 4.2, 3.1611493663164327, 5.2388506336835681}};
  for (const auto& want : r) {
    const Mos* got = nullptr;
    for (const Mos& m : mos)
      if (m.condition == want.condition && m.item == want.item) got = &m;
    ASSERT_TRUE(got) << want.condition << " " << want.item;
    EXPECT_EQ(got->participants, 5);
    EXPECT_NEAR(got->mean, want.mean, 1e-12);
    EXPECT_NEAR(got->ci_low, want.low, 1e-9);
    EXPECT_NEAR(got->ci_high, want.high, 1e-9);
  }
  EXPECT_EQ(mos.size(), 2u + 4u);  // 2 conditions, 2 items x 2 conditions
}

TEST_F(Ratings_, TheModelIsFittedOnTheRatingsPointsAgainstTheFirstCondition) {
  const std::vector<RatingsModel> models = FitRatingModels(Table(kAcr));
  ASSERT_EQ(models.size(), 1u);
  const RatingsModel& m = models[0];
  ASSERT_TRUE(m.fitted) << m.not_fitted;
  EXPECT_EQ(m.lowest_point, 1);
  EXPECT_EQ(m.points, 5);
  EXPECT_EQ(m.fit.thresholds.size(), 4);
  ASSERT_EQ(m.fit.beta.size(), 1);
  EXPECT_EQ(m.fit.names[0], "base");
  EXPECT_LT(m.fit.beta[0], 0);  // base is rated lower than ours
  EXPECT_EQ(m.participants, 5);
  EXPECT_EQ(m.items, 2);
  // The files for people and programs.
  const std::string text =
      WriteRatingsResults(Table(kAcr), MeanOpinionScores(Table(kAcr)), models, dir_);
  EXPECT_NE(text.find("rating: ours 4.00 [2.76, 5.24] base 2.70 [1.66, 3.74]"), std::string::npos)
      << text;
  for (const char* f : {"mos.csv", "mos_items.csv", "model.csv", "ratings.md"})
    EXPECT_TRUE(fs::exists(dir_ / f)) << f;
  report::WriteMosFigure(Table(kAcr), MeanOpinionScores(Table(kAcr)), dir_ / "mos");
  std::ifstream png(dir_ / "mos.png", std::ios::binary);
  std::string magic(8, '\0');
  png.read(magic.data(), 8);
  EXPECT_EQ(magic, "\x89PNG\r\n\x1a\n");
  EXPECT_GT(fs::file_size(dir_ / "mos.svg"), 1000u);
}

TEST_F(Ratings_, ASlidersRatingsGetTheLinearMixedModel) {
  const RatingsTable t = Table(
      "participant,item,condition,rating,question\n"
      "a,x,one,72.5,quality\na,x,two,40,quality\nb,x,one,80,quality\nb,x,two,55.5,quality\n");
  const std::vector<RatingsModel> models = FitRatingModels(t);
  ASSERT_EQ(models.size(), 1u);
  EXPECT_EQ(models[0].question, "quality");
  EXPECT_TRUE(models[0].fitted);
  EXPECT_TRUE(models[0].linear);
  ASSERT_EQ(models[0].lmm.beta.size(), 2);
  EXPECT_NEAR(models[0].lmm.beta[0], 76.25, 1e-6);  // the reference condition's mean
  EXPECT_NEAR(models[0].lmm.beta[1], 47.75 - 76.25, 1e-6);
  EXPECT_NEAR(MeanOpinionScores(t)[0].mean, 76.25, 1e-12);
}

// 20 observers who score each of 40 items x 4 conditions near its quality (on a 0-100
// slider, noise sd 6), one harsh observer 15 points below them all, and one erratic
// observer: BT.500's screening rejects the erratic one alone (the
// harsh one's outliers are all on one side), and the scores without him are the others'.
// (The erratic one scores uniformly within 40 points of the quality, without a bias; the
// kurtosis he gives each presentation widens its limit to sqrt(20) sd, so a milder one
// goes unnoticed by the procedure.) Of seeds 1 to 12 the erratic observer is rejected in 9:
// his outliers number about 25 of 160, so chance decides near the rule's 0.3 edge; no other
// observer is rejected in any. The test holds seed 10.
TEST_F(Ratings_, Bt500ScreeningRejectsTheErraticObserverAlone) {
  Random gen(10);
  std::string csv = "participant,item,condition,rating\n";
  for (int o = 0; o < 22; ++o)
    for (int i = 0; i < 40; ++i)
      for (int c = 0; c < 4; ++c) {
        const double quality = 20 + 15 * c + 0.75 * i;
        double v = quality + 6 * gen.Normal();
        if (o == 20) v -= 15;                                   // harsh
        if (o == 21) v = quality + 80 * (gen.Uniform() - 0.5);  // erratic
        csv += "o" + std::to_string(o) + ",i" + std::to_string(i) + ",c" + std::to_string(c) + "," +
               std::to_string(v) + "\n";
      }
  const RatingsTable t = Table(csv);
  const std::vector<ObserverScreening> s = ScreenObserversBt500(t);
  ASSERT_EQ(s.size(), 22u);
  for (const ObserverScreening& x : s) {
    EXPECT_EQ(x.rejected, x.participant == "o21")
        << x.participant << ": P " << x.above << ", Q " << x.below << " of " << x.presentations;
    EXPECT_EQ(x.presentations, 160);
  }
  EXPECT_GT(s[20].below, s[20].above);  // the harsh one: outliers below only
  const RatingsTable kept = WithoutRejected(t, s);
  EXPECT_EQ(kept.ratings.size(), t.ratings.size() - 160);
  const std::string md = WriteScreening(s, true, dir_);
  EXPECT_NE(md.find("1 observer rejected: o21 (rating: "), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(dir_ / "screening.csv"));
}

// The P.913 subject model of a table: the harsh observer's bias is the most negative,
// the erratic one's inconsistency the largest, each with its interval in the section and
// subject_model.csv (a row per clip's quality, per participant's bias and inconsistency).
TEST_F(Ratings_, TheSubjectModelFindsTheHarshAndTheErraticObserver) {
  Random gen(11);
  std::string csv = "participant,item,condition,rating\n";
  for (int o = 0; o < 12; ++o)
    for (int i = 0; i < 6; ++i)
      for (int c = 0; c < 3; ++c) {
        double v = 2 + c + 0.1 * i + 0.3 * gen.Normal();
        if (o == 10) v -= 1;                   // harsh
        if (o == 11) v += 1.5 * gen.Normal();  // erratic
        csv += "o" + std::to_string(o) + ",i" + std::to_string(i) + ",c" + std::to_string(c) + "," +
               std::to_string(v) + "\n";
      }
  const std::vector<SubjectModelResult> r = FitSubjectModels(Table(csv));
  ASSERT_EQ(r.size(), 1u);
  ASSERT_TRUE(r[0].fitted) << r[0].not_fitted;
  const auto& f = r[0].fit;
  for (int o = 0; o < 10; ++o) {
    EXPECT_LT(f.bias[10].value, f.bias[o].value);
    EXPECT_GT(f.inconsistency[11].value, f.inconsistency[o].value);
  }
  EXPECT_LT(f.bias[10].ci_high, 0);
  const std::string md = WriteSubjectModels(r, dir_);
  EXPECT_NE(md.find("| o10 | -"), std::string::npos) << md;
  std::ifstream in(dir_ / "subject_model.csv");
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 1 + 18 + 12 + 12);
}

// Differences to a reference: per participant the mean over items of the condition less
// the reference; kAcr's ours - base per participant (base as the reference): p1 (2 + 2) / 2,
// p2 (0 + 2) / 2, p3 (1 + 3) / 2, p4 (1 + 2) / 2, p5 (0 + 0) / 2.
TEST_F(Ratings_, DifferencesToTheReferenceAreEachParticipantsMeanDifference) {
  const std::vector<Mos> d = DifferencesToReference(Table(kAcr), "base");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].condition, "ours");
  EXPECT_EQ(d[0].participants, 5);
  EXPECT_NEAR(d[0].mean, (2 + 1 + 2 + 1.5 + 0) / 5.0, 1e-12);
  EXPECT_LT(d[0].ci_low, d[0].mean);
  EXPECT_GT(d[0].ci_high, d[0].mean);
  EXPECT_NE(WriteDifferences(d, "base", dir_).find("| rating | ours | 1.30 |"), std::string::npos);
}

// MUSHRA's post-screening: the hidden reference below 90 in more than 15 % of the items.
// Of 8 items, an observer below 90 in 2 (25 %) is rejected, one below in 1 (12.5 %) kept.
TEST_F(Ratings_, MushraPostScreeningRejectsWhoMissesTheHiddenReference) {
  std::string csv = "participant,item,condition,rating\n";
  for (const std::string o : {"a", "b", "c"})
    for (int i = 0; i < 8; ++i) {
      const bool low = (o == "b" && i < 2) || (o == "c" && i < 1);
      csv += o + ",i" + std::to_string(i) + ",ref," + (low ? "80" : "98") + "\n";
      csv += o + ",i" + std::to_string(i) + ",ours,60\n";
    }
  const std::vector<ObserverScreening> s = ScreenObserversMushra(Table(csv), "ref");
  ASSERT_EQ(s.size(), 3u);
  for (const ObserverScreening& x : s) {
    EXPECT_EQ(x.rule, "MUSHRA");
    EXPECT_EQ(x.presentations, 8);
    EXPECT_EQ(x.rejected, x.participant == "b") << x.participant << ": " << x.below;
  }
}

TEST_F(Ratings_, BadTablesAreRefusedAtTheirLine) {
  auto refusal = [&](const std::string& text) {
    try {
      Table(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal("participant,item,rating\na,x,3\n").find("missing columns: condition"),
            std::string::npos);
  EXPECT_NE(refusal("participant,item,condition,rating\na,x,one,good\n")
                .find("ratings.csv:2: rating 'good' is not a number"),
            std::string::npos);
  EXPECT_NE(
      refusal("participant,item,condition,rating\n,x,one,3\n").find(":2: participant is empty"),
      std::string::npos);
  EXPECT_NE(refusal("participant,item,condition,rating\na,x,one,3\nb,x,one,4\n")
                .find("rates one condition only (one)"),
            std::string::npos);
}

}  // namespace
}  // namespace facestudy::study
