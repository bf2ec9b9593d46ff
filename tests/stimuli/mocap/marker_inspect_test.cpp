// `facestudy inspect` of a marker file: the facts of the file in both spellings, as the
// command printed them before they moved here.
#include "stimuli/mocap/marker_inspect.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "stimuli/mocap/c3d.h"
#include "stimuli/mocap/marker_csv.h"
#include "tests/temp_dir.h"

namespace facestudy::mocap {
namespace {

// Two markers at 100 Hz over 5 frames; B is missing at frames 1 and 2 (one gap of 2).
MarkerSequence TwoMarkers() {
  MarkerSequence s;
  s.rate_hz = 100;
  s.labels = {"A", "B"};
  s.Resize(5);
  for (int f = 0; f < 5; ++f) {
    s.at(f, 0) = Eigen::Vector3d(f, 2, 3);
    if (f != 1 && f != 2) s.at(f, 1) = Eigen::Vector3d(4, f, 6);
  }
  return s;
}

class MarkerInspect : public test::TempDir {};

TEST_F(MarkerInspect, AMarkerCsvReportsRateFramesLabelsAndItsGap) {
  const auto path = Write("m.csv", SerializeMarkerCsv(TwoMarkers())).string();
  const InspectReport r = InspectMarkerFile(path);
  EXPECT_EQ(r.text, path +
                        ": csv\n"
                        "  rate       100 Hz\n"
                        "  frames     5 (0.050 s)\n"
                        "  units      mm (read as mm)\n"
                        "  markers    2\n"
                        "  labels     A B\n"
                        "  missing    2 samples in 1 gaps (longest 2 frames)\n");
  ASSERT_EQ(r.json.back(), '\n');
  const auto j = nlohmann::json::parse(r.json);
  EXPECT_EQ(j["file"], path);
  EXPECT_EQ(j["format"], "csv");
  EXPECT_EQ(j["frames"], 5);
  EXPECT_NEAR(j["duration_s"].get<double>(), 0.05, 1e-12);
  EXPECT_EQ(j["missing_samples"], 2);
  EXPECT_EQ(j["gaps"]["count"], 1);
  EXPECT_EQ(j["gaps"]["longest_frames"], 2);
  ASSERT_EQ(j["gaps"]["markers_with_gaps"].size(), 1u);
  EXPECT_EQ(j["gaps"]["markers_with_gaps"][0]["label"], "B");
  EXPECT_EQ(j["gaps"]["markers_with_gaps"][0]["missing_frames"], 2);
  EXPECT_FALSE(j.contains("c3d"));
  EXPECT_EQ(r.json, j.dump(2) + "\n");  // keys sorted, indented by 2
}

TEST_F(MarkerInspect, AC3dAddsItsProcessorPointFormatAndAnalogChannels) {
  const auto path = (dir_ / "m.c3d").string();
  C3dWriteOptions o;
  o.processor = C3dProcessor::kDec;
  o.float_data = false;
  WriteC3d(TwoMarkers(), path, o);
  const InspectReport r = InspectMarkerFile(path);
  const auto j = nlohmann::json::parse(r.json);
  EXPECT_EQ(j["format"], "c3d");
  EXPECT_EQ(j["c3d"]["processor"], "dec");
  EXPECT_EQ(j["c3d"]["point_format"], "int16");
  EXPECT_EQ(j["c3d"]["analog_channels"], 0);
  EXPECT_EQ(j["frames"], 5);
  EXPECT_EQ(r.text.rfind(path + ": c3d\n  processor  dec, int16 points, 0 analog channels "
                                "(skipped)\n  rate       100 Hz\n",
                         0),
            0u)
      << r.text;
}

}  // namespace
}  // namespace facestudy::mocap
