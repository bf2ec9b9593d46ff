// `facestudy inspect` of a blendshape capture: the facts of the take in both spellings.
#include "stimuli/capture/capture_inspect.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "tests/temp_dir.h"

namespace facestudy::capture {
namespace {

class CaptureInspect : public test::TempDir {};

// An AU-named blendshape CSV: 30 frames at 30 Hz of AU06 and AU12, no head, no gaze.
TEST_F(CaptureInspect, ABlendshapeCsvReportsItsFormatFramesAndAus) {
  std::string csv = "time_s,AU06,AU12\n";
  for (int f = 0; f < 30; ++f) {
    char row[64];
    std::snprintf(row, sizeof row, "%.6f,%.2f,%.2f\n", f / 30.0, 0.01 * f, 0.02 * f);
    csv += row;
  }
  const auto path = Write("take.csv", csv).string();
  const mocap::InspectReport r = InspectCapture(path, CaptureOptions{});
  const auto j = nlohmann::json::parse(r.json);
  EXPECT_EQ(j["format"], "capture");
  EXPECT_EQ(j["capture_format"], "blendshape-csv");
  EXPECT_EQ(j["frames"], 30);
  EXPECT_NEAR(j["rate_hz"].get<double>(), 30, 1e-6);
  EXPECT_EQ(j["au_channels"], nlohmann::json({"AU06", "AU12"}));
  EXPECT_FALSE(j["head_rotation"].get<bool>());
  EXPECT_EQ(j["gaze"], "none");
  EXPECT_EQ(j["gaps"]["frames"], 0);
  EXPECT_EQ(r.text.rfind(path + ": blendshape-csv capture\n  rate       30 Hz\n  frames     30 "
                                "(1.000 s)\n  AUs        AU06 AU12\n",
                         0),
            0u)
      << r.text;
  EXPECT_NE(r.text.find("\n  head       none\n  gaze       none\n  gaps       0 frames (0 "
                        "filled, 0 left; longest 0 frames)\n"),
            std::string::npos)
      << r.text;
}

}  // namespace
}  // namespace facestudy::capture
