// Each participant's consistency over repeated blocks: a known answer computed by hand,
// the order of the repeats by block, participants without a repeat left out, a table's
// block column read and a bad one refused, and the console's summary.
#include "analysis/study/rating_consistency.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "facestudy/common/input_error.h"
#include "tests/temp_dir.h"

namespace facestudy::study {
namespace {

using RatingConsistencyTest = test::TempDir;

RatingsTable Table() {
  RatingsTable t;
  t.questions = {"quality"}, t.conditions = {"A", "B"};
  // P1 rates three clips in block 2 first (listed first), then in block 1; P2 once each.
  const double second[] = {2, 3, 4}, first[] = {1, 2, 4};
  const char* cells[][2] = {{"I1", "A"}, {"I1", "B"}, {"I2", "A"}};
  for (int k = 0; k < 3; ++k)
    t.ratings.push_back({"P1", cells[k][0], cells[k][1], "quality", second[k], 0, 2});
  for (int k = 0; k < 3; ++k)
    t.ratings.push_back({"P1", cells[k][0], cells[k][1], "quality", first[k], 0, 1});
  for (int k = 0; k < 3; ++k)
    t.ratings.push_back({"P2", cells[k][0], cells[k][1], "quality", 3, 0, 1});
  return t;
}

TEST_F(RatingConsistencyTest, FirstAgainstSecondRatingByBlockWithAKnownAnswer) {
  const std::vector<Consistency> c = RatingConsistency(Table());
  ASSERT_EQ(c.size(), 1u);  // P2 rated nothing twice
  EXPECT_EQ(c[0].participant, "P1");
  EXPECT_EQ(c[0].cells, 3);
  // Block 1 (1, 2, 4) against block 2 (2, 3, 4): r = 5 / sqrt(14/3 * 2) / 3 ... by hand:
  // means 7/3 and 3; sxy = (-4/3)(-1) + (-1/3)(0) + (5/3)(1) = 3; sxx = 42/9; syy = 2.
  EXPECT_NEAR(c[0].r, 3 / std::sqrt(42.0 / 9 * 2), 1e-12);
  EXPECT_NEAR(c[0].mean_abs_difference, 2.0 / 3, 1e-12);
  WriteConsistency(c, dir_);
  std::ifstream csv(dir_ / "consistency.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "question,participant,cells,r,mean_abs_difference");
  EXPECT_EQ(ConsistencySummary(c),
            "consistency over repeated blocks: median r 0.98 over 1 participant");
  EXPECT_EQ(WriteConsistency({}, dir_ / "none"), "");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "none"));
}

TEST_F(RatingConsistencyTest, ATablesBlockColumnIsReadAndABadOneRefused) {
  const auto p = Write("r.csv",
                       "participant,item,condition,rating,block\nP1,I1,A,2,1\nP1,I1,B,3,1\n"
                       "P1,I1,A,3,2\n");
  const RatingsTable t = ReadRatings(p);
  EXPECT_EQ(t.ratings[2].block, 2);
  try {
    ReadRatings(Write("bad.csv",
                      "participant,item,condition,rating,block\nP1,I1,A,2,1.5\n"
                      "P1,I1,B,3,1\n"));
    ADD_FAILURE() << "a block of 1.5 was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("block"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace facestudy::study
