// A capture file as a take (capture_file.h): solved with its warnings, converted to the
// weights and head pose CSVs, and told apart from a marker CSV.

#include "stimuli/capture/capture_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/weights_table.h"
#include "tests/temp_dir.h"

namespace facestudy::capture {
namespace {

namespace fs = std::filesystem;
using CaptureFile = test::TempDir;

// A 5-frame take at 10 Hz: a smile stronger on the left peaking at frame 2, a blink at 3.
const char* kSmile =
    "time_s,AU06,AU12L,AU12R,AU45\n"
    "0.0,0.0,0.0,0.0,0\n0.1,0.2,0.3,0.1,0\n0.2,0.4,0.6,0.2,0\n0.3,0.2,0.3,0.1,1\n"
    "0.4,0.0,0.0,0.0,0\n";

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(CaptureFileWarnings, OneTextForAbsentChannelsAndHeldGaps) {
  EXPECT_EQ(AbsentChannelsWarning({"AU09", "AU20"}), "no channel for AU09 AU20: weight 0");
  mocap::GapFillReport r;
  r.left.push_back({{0, 3, 7}, "AU12", "at the end"});
  EXPECT_EQ(HeldGapWarnings(r),
            std::vector<std::string>{"frames 3-9 left missing (at the end): held"});
}

TEST_F(CaptureFile, SolvesOnTheBasisAndWarnsOfAbsentChannels) {
  CaptureFileOptions o;
  o.aus = {"AU06", "AU12", "AU26"};
  o.unfiltered_a = true;
  const CaptureFileSolution s = SolveCaptureFile(Write("cap.csv", kSmile), o);
  EXPECT_EQ(s.take.frames(), 5);
  EXPECT_NEAR(s.solution.a.weights(1, 2), 0.4, 1e-12);  // AU12: the mean of its sides
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_EQ(s.warnings.back(), "no channel for AU26: weight 0");
  EXPECT_EQ(s.a_raw.weights.rows(), 3);
  EXPECT_NEAR(s.a_raw.weights(1, 2), 0.4, 1e-12);  // no low-pass asked: the same
  // No basis given: the capture's own AUs.
  const CaptureFileSolution own = SolveCaptureFile(dir_ / "cap.csv", {});
  EXPECT_EQ(own.solution.a.labels, (std::vector<std::string>{"AU06", "AU12", "AU45"}));
}

TEST_F(CaptureFile, ConvertsToWeightsAndHeadPoseBesideThem) {
  const fs::path in = Write("cap.csv", kSmile);
  EXPECT_THROW(ConvertCaptureToCsv(in, dir_ / "w.c3d", {}), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "w.c3d"));
  const CaptureConversion c = ConvertCaptureToCsv(in, dir_ / "w.csv", {});
  EXPECT_EQ(c.head_pose, dir_ / "w_head_pose.csv");
  EXPECT_EQ(c.aus, 4);
  EXPECT_EQ(c.frames, 5);
  EXPECT_DOUBLE_EQ(c.rate_hz, 10.0);
  const formats::WeightsTable w = formats::ReadWeightsCsv(dir_ / "w.csv");
  EXPECT_EQ(w.labels, (std::vector<std::string>{"AU06", "AU12L", "AU12R", "AU45"}));
  EXPECT_DOUBLE_EQ(w.weights[2][1], 0.6);
  EXPECT_TRUE(std::isnan(w.residual_mm[0]));
  const std::string pose = Slurp(c.head_pose);
  EXPECT_EQ(pose.substr(0, pose.find('\n')), "frame,time_s,qw,qx,qy,qz,tx_mm,ty_mm,tz_mm");
  EXPECT_NE(pose.find("\n0,0.000000,1.00000000,0.00000000,0.00000000,0.00000000,0.0000,0.0000,"
                      "0.0000\n"),
            std::string::npos)
      << pose;
  EXPECT_NE(c.BriefReport().find(": blendshape-csv capture, 4 AUs x 5 frames at 10 Hz, 0 gap "
                                 "frames; head pose in "),
            std::string::npos)
      << c.BriefReport();
}

TEST_F(CaptureFile, ReadsAsCaptureUnlessAMarkerCsv) {
  EXPECT_TRUE(ReadsAsCapture(Write("cap.CSV", kSmile), CaptureFormat::kAuto));
  EXPECT_FALSE(ReadsAsCapture(Write("m.csv", "frame,time_s,A_x,A_y,A_z\n0,0,1,2,3\n"),
                              CaptureFormat::kAuto));
  EXPECT_TRUE(ReadsAsCapture(Write("junk.csv", "a;b\n"), CaptureFormat::kAuto));
  EXPECT_FALSE(ReadsAsCapture(dir_ / "take.c3d", CaptureFormat::kAuto));
  EXPECT_TRUE(ReadsAsCapture(dir_ / "take.c3d", CaptureFormat::kOpenFace));
}

// The file an InputError of ConvertTakeFile names, or "no error".
std::string BlamedFile(const fs::path& in, const fs::path& out) {
  try {
    ConvertTakeFile(in, out, {});
  } catch (const InputError& e) {
    return e.file();
  }
  return "no error";
}

TEST_F(CaptureFile, ABrokenTakeIsBlamedBeforeTheOutputsName) {
  const std::map<std::string, std::string> broken = {
      {"empty", ""},
      {"garbage", "hello world\nfoo bar\n"},
      {"no_frames", "frame,time_s,A_x,A_y,A_z\n"},
      {"swapped_header", "time_s,frame,A_x,A_y,A_z\n0,0,1,2,3\n0.01,1,1,2,3\n"},
      {"semicolons", "frame;time_s;A_x;A_y;A_z\n0;0;1;2;3\n1;0.01;1;2;3\n"},
      {"byte_order_mark",
       "\xef\xbb\xbf"
       "frame,time_s,A_x,A_y,A_z\n0,0,1,2,3\n1,0.01,1,2,3\n"}};
  for (const auto& [name, text] : broken) {
    const fs::path in = Write(name + ".csv", text);
    for (const char* out : {"x.c3d", "x.xyz", "x.csv"})
      EXPECT_EQ(BlamedFile(in, dir_ / out), in.string()) << name << " -> " << out;
    EXPECT_FALSE(fs::exists(dir_ / "x.c3d")) << name;
  }
  // A good take is told what OUT cannot be: a capture a weights CSV, markers a marker file.
  const fs::path capture = Write("cap.csv", kSmile);
  EXPECT_EQ(BlamedFile(capture, dir_ / "w.c3d"), (dir_ / "w.c3d").string());
  const fs::path markers = Write("m.csv", "frame,time_s,A_x,A_y,A_z\n0,0,1,2,3\n1,0.01,1,2,3\n");
  EXPECT_EQ(BlamedFile(markers, dir_ / "m.xyz"), (dir_ / "m.xyz").string());
}

TEST_F(CaptureFile, ConvertsACaptureOrMarkerData) {
  const TakeConversion w = ConvertTakeFile(Write("cap.csv", kSmile), dir_ / "w.csv", {});
  EXPECT_TRUE(w.capture);
  EXPECT_EQ(w.weights.frames, 5);
  EXPECT_EQ(w.BriefReport(), w.weights.BriefReport());
  EXPECT_TRUE(fs::exists(dir_ / "w_head_pose.csv"));
  const TakeConversion m = ConvertTakeFile(
      Write("m.csv", "frame,time_s,A_x,A_y,A_z\n0,0,1,2,3\n1,0.01,,,\n"), dir_ / "m.trc", {});
  EXPECT_FALSE(m.capture);
  EXPECT_EQ(m.BriefReport(),
            (dir_ / "m.trc").string() + ": 1 markers x 2 frames at 100 Hz, 1 missing samples");
  EXPECT_TRUE(fs::exists(dir_ / "m.trc"));
}

}  // namespace
}  // namespace facestudy::capture
