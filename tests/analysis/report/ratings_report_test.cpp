// The report of a rating study: a simulated MUSHRA table (a hidden reference near 100, two
// methods, an anchor, one observer who rates the reference low) analysed as `analyze
// --ratings` does; report.md read as a person reads it: the study's own conditions, the
// differences to the reference, the screening naming the observer it rejected, the
// subject model; no code names. And the box plot's five numbers equal R's
// quantile(type = 7) with boxplot's 1.5 box-length whiskers.
#include "analysis/report/ratings_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>

#include "analysis/report/mos_figure.h"
#include "analysis/report/mushra_figure.h"
#include "tests/temp_dir.h"

namespace facestudy::report {
namespace {

using RatingsReport = test::TempDir;

TEST(MushraBox, FiveNumbersAsRsQuantileType7) {
  // R: x <- c(1, 2, 3, 4, 5, 6, 7, 8, 9, 40); quantile(x, c(.25, .5, .75)) -> 3.25 5.5 7.75
  const BoxStats s = BoxOf({9, 2, 40, 4, 5, 6, 7, 8, 3, 1});
  EXPECT_DOUBLE_EQ(s.q1, 3.25);
  EXPECT_DOUBLE_EQ(s.median, 5.5);
  EXPECT_DOUBLE_EQ(s.q3, 7.75);
  EXPECT_DOUBLE_EQ(s.low, 1);
  EXPECT_DOUBLE_EQ(s.high, 9);  // 40 lies beyond 7.75 + 1.5 * 4.5
  EXPECT_EQ(s.outliers, (std::vector<double>{40}));
}

// 10 participants x 6 items of a hidden reference (near 100), two methods and an anchor;
// P10 rates the hidden reference 60 throughout.
study::RatingsTable MushraTable() {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 6);
  study::RatingsTable t;
  t.file = "mushra.csv";
  t.questions = {"naturalness"};
  t.conditions = {"real", "ours", "theirs", "anchor_frame_drop"};
  const double quality[] = {0, 70, 50, 20};
  for (int p = 1; p <= 10; ++p)
    for (int i = 1; i <= 6; ++i)
      for (int c = 0; c < 4; ++c) {
        double v = c == 0 ? 100 - std::abs(noise(rng)) / 3 : quality[c] + noise(rng);
        if (p == 10 && c == 0) v = 60;  // rates the hidden reference far below 90
        t.ratings.push_back({"P" + std::to_string(p), "item" + std::to_string(i),
                             t.conditions[static_cast<size_t>(c)], "naturalness", v, 0});
      }
  return t;
}

TEST(RatingScreeningRules, TheStudysDeclaredRulesAndBoundsAreTheOnesApplied) {
  study::RatingsTable t = MushraTable();
  // None declared: both at their standards; P10 is rejected by BS.1534's rule.
  auto rows = study::ScreeningExclusionRows(study::ScreenObservers(t, "real"));
  EXPECT_NE(
      std::find(rows.begin(), rows.end(),
                std::vector<std::string>{"P10", "hidden_reference_below_90_above", "1", "0.15"}),
      rows.end());
  // Only BT.500's declared: the hidden reference rule is not applied.
  t.rules = {{study::kBt500Rule, 0.05, 12}};
  for (const auto& r : study::ScreeningExclusionRows(study::ScreenObservers(t, "real")))
    EXPECT_NE(r[1], study::kMushraRule);
  // BS.1534's at 1: nobody's share of items exceeds it.
  t.rules = {{study::kMushraRule, 1.0, 12}};
  EXPECT_EQ(study::ScreeningExclusionRows(study::ScreenObservers(t, "real")).size(), 1u);
  // ... and without a reference it cannot apply.
  t.rules = {{study::kMushraRule, 0.15, 12}};
  EXPECT_TRUE(study::ScreenObservers(t, "").empty());
}

TEST_F(RatingsReport, AMushraStudyReadsInItsOwnWords) {
  const study::RatingsTable t = MushraTable();
  RatingsReportInput in{&t, study::MeanOpinionScores(t), {}, "real", {}, {}, true, {}};
  in.screening = study::ScreenObserversMushra(t, "real");
  const study::RatingsTable kept = study::WithoutRejected(t, in.screening);
  in.table = &kept;
  in.mos = study::MeanOpinionScores(kept);
  in.differences = study::DifferencesToReference(kept, "real");
  in.models = study::FitRatingModels(kept);
  in.subjects = study::FitSubjectModels(kept);
  WriteMosFigure(kept, in.mos, dir_ / "mos");
  WriteRatingsReport(in, dir_);
  std::ifstream f(dir_ / "report.md");
  std::stringstream s;
  s << f.rdbuf();
  const std::string md = s.str();
  for (const char* said : {"naturalness", "difference to the reference, real", "| ours | 9 |",
                           "| BS.1534 (hidden reference) | naturalness | P10 | 6 | 0 | 6 |",
                           "left out of everything", "ITU-T P.913", "mushra.png"})
    EXPECT_NE(md.find(said), std::string::npos) << said << "\n" << md;
  for (const char* code : {"ci_low", "mos_items", "RatingsModel", "preference for", "technique"})
    EXPECT_EQ(md.find(code), std::string::npos) << code;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "report.html"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "mushra.svg"));
}

}  // namespace
}  // namespace facestudy::report
