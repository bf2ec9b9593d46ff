#include "stimuli/mocap/trc.h"

#include <gtest/gtest.h>

#include "facestudy/common/input_error.h"

namespace facestudy::mocap {
namespace {

MarkerSequence Small() {
  MarkerSequence s;
  s.rate_hz = 120;
  s.labels = {"HEADL", "LMC", "RMC"};
  s.Resize(4);
  for (int f = 0; f < 4; ++f)
    for (int m = 0; m < 3; ++m)
      s.at(f, m) = Eigen::Vector3d(f + 0.125, m * 10.5, -f * m - 0.000001 * f);
  s.at(2, 1).setConstant(std::nan(""));
  return s;
}

TEST(Trc, RoundTripKeepsLabelsRateMissingAndMicrometres) {
  const MarkerSequence s = Small();
  const MarkerSequence r = ParseTrc(SerializeTrc(s, "x.trc"), "x.trc");
  EXPECT_EQ(r.labels, s.labels);
  EXPECT_EQ(r.rate_hz, 120);
  ASSERT_EQ(r.frames(), 4);
  EXPECT_TRUE(r.missing(2, 1));
  for (int f = 0; f < 4; ++f)
    for (int m = 0; m < 3; ++m)
      if (!s.missing(f, m)) {
        EXPECT_NEAR((r.at(f, m) - s.at(f, m)).norm(), 0, 1e-6);
      }
}

TEST(Trc, MetresAreReadAsMillimetres) {
  std::string t = SerializeTrc(Small(), "x.trc");
  t.replace(t.find("\tmm\t"), 4, "\tm\t");
  const MarkerSequence r = ParseTrc(t, "x.trc");
  EXPECT_NEAR(r.at(1, 1).y(), 10500.0, 1e-6);
}

int ErrorLine(const std::string& text, std::string* what) {
  try {
    ParseTrc(text, "bad.trc");
  } catch (const InputError& e) {
    *what = e.what();
    return e.line();
  }
  return -1;
}

TEST(TrcBadInput, NanCoordinateNamesTheLine) {
  std::string t = SerializeTrc(Small(), "x.trc");
  const size_t row = t.find("\n2\t");  // frame 2 is line 8
  t.replace(t.find("1.125", row), 5, "NaN");
  std::string what;
  EXPECT_EQ(ErrorLine(t, &what), 8);
  EXPECT_NE(what.find("NaN"), std::string::npos) << what;
}

TEST(TrcBadInput, RowWithTooFewFields) {
  std::string t = SerializeTrc(Small(), "x.trc");
  t += "5\t0.04\t1\t2\n";
  std::string what;
  EXPECT_EQ(ErrorLine(t, &what), 11);
  EXPECT_NE(what.find("expected 11"), std::string::npos) << what;
}

TEST(TrcBadInput, DuplicateLabelsAreRefused) {
  MarkerSequence seq = Small();
  seq.labels[1] = seq.labels[0];  // two markers of one name: which is which?
  std::string what;
  EXPECT_EQ(ErrorLine(SerializeTrc(seq, "x.trc"), &what), 4);
  EXPECT_NE(what.find("appears twice"), std::string::npos) << what;
}

TEST(TrcBadInput, NotATrcFile) {
  std::string what;
  EXPECT_EQ(ErrorLine("hello\n", &what), 1);
}

}  // namespace
}  // namespace facestudy::mocap
