#include "stimuli/mocap/marker_csv.h"

#include <gtest/gtest.h>

#include "facestudy/common/input_error.h"

namespace facestudy::mocap {
namespace {

TEST(MarkerCsv, HeaderAndEmptyCellsAsSpecified) {
  MarkerSequence s;
  s.rate_hz = 100;
  s.labels = {"A", "B"};
  s.Resize(2);
  s.at(0, 0) = Eigen::Vector3d(1, 2, 3);
  s.at(0, 1) = Eigen::Vector3d(4.5, 5, 6);
  s.at(1, 0) = Eigen::Vector3d(7, 8, 9.25);
  const std::string t = SerializeMarkerCsv(s);
  EXPECT_EQ(t, "frame,time_s,A_x,A_y,A_z,B_x,B_y,B_z\n0,0,1,2,3,4.5,5,6\n1,0.01,7,8,9.25,,,\n");
  const MarkerSequence r = ParseMarkerCsv(t, "x.csv");
  EXPECT_EQ(r.labels, s.labels);
  EXPECT_DOUBLE_EQ(r.rate_hz, 100);
  EXPECT_TRUE(r.missing(1, 1));
  EXPECT_EQ(r.at(1, 0), Eigen::Vector3d(7, 8, 9.25));
}

TEST(MarkerCsv, ALabelWithACommaOrAQuoteIsQuoted) {
  MarkerSequence s;
  s.rate_hz = 50;
  s.labels = {"nose, tip", "say \"a\""};
  s.Resize(1);
  s.at(0, 0) = Eigen::Vector3d(1, 2, 3);
  s.at(0, 1) = Eigen::Vector3d(-4, 0.5, 6);
  EXPECT_EQ(SerializeMarkerCsv(s),
            "frame,time_s,\"nose, tip_x\",\"nose, tip_y\",\"nose, tip_z\","
            "\"say \"\"a\"\"_x\",\"say \"\"a\"\"_y\",\"say \"\"a\"\"_z\"\n"
            "0,0,1,2,3,-4,0.5,6\n");
}

TEST(MarkerCsvBadInput, ShortRowNamesTheLine) {
  try {
    ParseMarkerCsv("frame,time_s,A_x,A_y,A_z\n0,0,1,2,3\n1,0.01,1,2\n", "x.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
}

TEST(MarkerCsvBadInput, DuplicateLabelsAreRefused) {
  try {
    ParseMarkerCsv("frame,time_s,A_x,A_y,A_z,A_x,A_y,A_z\n0,0,1,2,3,4,5,6\n", "x.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("marker label 'A' appears twice"), std::string::npos);
  }
}

// Frames counted one per row: a jump would put every later sample at the wrong time.
TEST(MarkerCsvBadInput, FrameNumbersThatJumpAreRefused) {
  const std::string head = "frame,time_s,A_x,A_y,A_z\n";
  EXPECT_NO_THROW(ParseMarkerCsv(head + "0,0,1,2,3\n1,0.01,1,2,3\n2,0.02,,,\n", "x.csv"));
  for (const char* rows :
       {"0,0,1,2,3\n1,0.01,1,2,3\n5,0.02,1,2,3\n", "0,0,1,2,3\n1,0.01,1,2,3\n1,0.02,1,2,3\n"}) {
    try {
      ParseMarkerCsv(head + rows, "x.csv");
      ADD_FAILURE() << rows;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 4) << e.what();
      EXPECT_NE(std::string(e.what()).find("follows frame 1: rows must be consecutive"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW(ParseMarkerCsv(head + "0,0,1,2,3\nx,0.01,1,2,3\n", "x.csv"), InputError);
}

}  // namespace
}  // namespace facestudy::mocap
