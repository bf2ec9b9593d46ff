// The weights CSV and head pose CSV (facestudy/formats/weights_table.h): the head pose's
// file name, and a write-then-read round trip of the weights.

#include "facestudy/formats/weights_table.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/temp_dir.h"

namespace facestudy::formats {
namespace {

using WeightsTableFile = test::TempDir;

TEST(HeadPosePathFor, IsBesideTheWeightsNamedByTheirStem) {
  EXPECT_EQ(HeadPosePathFor("weights/happy_A.csv"),
            std::filesystem::path("weights/happy_A_head_pose.csv"));
  EXPECT_EQ(HeadPosePathFor("out.csv"), std::filesystem::path("out_head_pose.csv"));
  EXPECT_EQ(HeadPosePathFor("/tmp/a.b.csv"), std::filesystem::path("/tmp/a.b_head_pose.csv"));
}

TEST_F(WeightsTableFile, RoundTripsWeightsAndAnEmptyResidual) {
  WeightsTable t;
  t.rate_hz = 120;
  t.labels = {"AU01", "AU12"};
  t.weights = {{0.25, 1}, {0.5, 0.125}};
  t.residual_mm = {0.5, NAN};
  EXPECT_EQ(FormatWeightsCsv(t),
            "frame,time_s,AU01,AU12,residual_mm\n"
            "0,0.000000,0.250000,1.000000,0.5000\n"
            "1,0.008333,0.500000,0.125000,\n");
  WriteWeightsCsv(t, dir_ / "w.csv");
  const WeightsTable r = ReadWeightsCsv(dir_ / "w.csv");
  EXPECT_EQ(r.labels, t.labels);
  EXPECT_DOUBLE_EQ(r.weights[1][1], 0.125);
  EXPECT_DOUBLE_EQ(r.residual_mm[0], 0.5);
  EXPECT_TRUE(std::isnan(r.residual_mm[1]));
  EXPECT_NEAR(r.rate_hz, 120, 0.01);
  EXPECT_EQ(r.time_s, (std::vector<double>{0, 0.008333}));  // as the file holds them
}

TEST_F(WeightsTableFile, ALabelWithACommaOrAQuoteIsQuotedAndReadBack) {
  WeightsTable t;
  t.rate_hz = 2;
  t.labels = {"AU12", "smile, left", "say \"ah\""};
  t.weights = {{0.5, 0.25, 1}, {1, 0, 0.75}};
  t.residual_mm = {0.125, 0.25};
  EXPECT_EQ(FormatWeightsCsv(t),
            "frame,time_s,AU12,\"smile, left\",\"say \"\"ah\"\"\",residual_mm\n"
            "0,0.000000,0.500000,0.250000,1.000000,0.1250\n"
            "1,0.500000,1.000000,0.000000,0.750000,0.2500\n");
  WriteWeightsCsv(t, dir_ / "q.csv");
  const WeightsTable r = ReadWeightsCsv(dir_ / "q.csv");
  EXPECT_EQ(r.labels, t.labels);
  EXPECT_EQ(r.weights, t.weights);
  EXPECT_DOUBLE_EQ(r.rate_hz, 2);
}

TEST(HeadPoseCsv, WritesEightDecimalsOfRotationAndFourOfTranslation) {
  HeadPoseTable h;
  h.rate_hz = 4;
  h.poses = {{1, 0, 0, 0, 0, 0, 0}, {0.5, -0.5, 0.5, -0.5, 1.25, -2.5, 1000}};
  EXPECT_EQ(FormatHeadPoseCsv(h),
            "frame,time_s,qw,qx,qy,qz,tx_mm,ty_mm,tz_mm\n"
            "0,0.000000,1.00000000,0.00000000,0.00000000,0.00000000,0.0000,0.0000,0.0000\n"
            "1,0.250000,0.50000000,-0.50000000,0.50000000,-0.50000000,1.2500,-2.5000,1000.0000\n");
}

}  // namespace
}  // namespace facestudy::formats
