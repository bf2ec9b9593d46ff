// BuildStimulusSet end to end on the built-in actors, one take only (happy.c3d, as
// tests/cli/cli_test.sh makes its two-take folder): the manifest's values, the files it
// names, and the weights and head pose CSVs beside the movies.

#include "stimuli/stimulus_set/stimulus_set.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "facestudy/formats/weights_table.h"
#include "stimuli/actors/dataset.h"
#include "tests/temp_dir.h"

namespace facestudy::stimulus_set {
namespace {

namespace fs = std::filesystem;
using BuildStimulusSet_ = test::TempDir;

std::string FirstLine(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST_F(BuildStimulusSet_, OneBuiltInTakeGivesItsManifestAndFiles) {
  actors::ActorDatasetOptions ao;
  ao.quiet = true;
  actors::WriteActorDataset(dir_ / "actors", ao);
  StimulusSetOptions o = ActorsStimulusOptions(dir_ / "actors");
  fs::create_directories(dir_ / "one");
  fs::copy_file(o.takes / "happy.c3d", dir_ / "one" / "happy.c3d");
  o.takes = dir_ / "one";
  o.quiet = true;
  o.render_threads = 2;
  StimulusSetSummary s;
  try {
    s = BuildStimulusSet(o, dir_ / "set");
  } catch (const InputError& e) {
    if (std::string(e.what()).find("no EGL display") != std::string::npos)
      GTEST_SKIP() << "no EGL display on this machine";
    throw;
  }
  EXPECT_EQ(s.expressions, 1);
  EXPECT_EQ(s.movies, 2);  // techniques A and B
  ASSERT_GT(s.plot_rate_hz, 0) << "the Happy take's decompositions are kept for the plot";
  EXPECT_DOUBLE_EQ(s.plot_rate_hz, 120.0);
  EXPECT_EQ(s.plot_item, "Happy");  // Figure 5's item: the only one with weights of A and B
  EXPECT_EQ(s.plot_picture, fs::path("pictures/figure5_happy.png"));

  const formats::StimulusManifest m = formats::ReadStimulusManifest(dir_ / "set" / "manifest.json");
  EXPECT_EQ(m.conditions, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(m.fps, 30);
  EXPECT_EQ(m.width, 480);
  EXPECT_EQ(m.height, 640);
  EXPECT_EQ(m.motion_blur_subframes, 4);
  EXPECT_EQ(m.eyes, "none");  // the paper's: a marker take has no gaze of a capture
  EXPECT_EQ(m.lighting, "Blinn per vertex");
  EXPECT_FALSE(m.basis.empty());
  ASSERT_EQ(m.expressions.size(), 1u);
  const formats::ManifestExpression& e = m.expressions[0];
  EXPECT_EQ(e.name, "Happy");  // from the ground truth, not the file stem
  EXPECT_EQ(e.take, "happy.c3d");
  EXPECT_EQ(e.Movie("A"), "happy_A.mp4");
  EXPECT_EQ(e.Movie("B"), "happy_B.mp4");
  EXPECT_EQ(e.weights.at("A"), "weights/happy_A.csv");
  EXPECT_EQ(e.gltf.at("B"), "gltf/happy_B.glb");
  EXPECT_EQ(e.head_pose, "weights/happy_head_pose.csv");
  // 120 Hz sub-frames, four to a 30 fps movie frame.
  EXPECT_EQ(e.frames, s.frames / 2);
  EXPECT_EQ(e.frames, static_cast<int>(s.plot_a.weights.cols()) / 4);
  EXPECT_NEAR(e.duration_s, e.frames / 30.0, 1e-12);
  EXPECT_GE(e.peak_frame_120hz, 0);
  EXPECT_LT(e.peak_frame_120hz, s.plot_a.weights.cols());
  EXPECT_GT(e.head_speed_mm_s, 0);
  EXPECT_GT(e.mesh_difference_mm, 0);  // A and B differ
  EXPECT_EQ(e.sha256.at("A").size(), 64u);
  EXPECT_NE(e.sha256.at("A"), e.sha256.at("B"));
  for (const char* t : {"A", "B"}) {
    EXPECT_GT(e.residual_mm_rms.at(t), 0) << t;
    EXPECT_GT(e.face_coverage_start.at(t), 0.3) << t;
    EXPECT_LT(e.face_coverage_start.at(t), 0.7) << t;
    EXPECT_GT(fs::file_size(dir_ / "set" / e.Movie(t)), 1000u) << t;
  }
  // The weights of A: one column per basis AU, a row per 120 Hz sub-frame.
  const formats::WeightsTable w = formats::ReadWeightsCsv(dir_ / "set" / e.weights.at("A"));
  EXPECT_EQ(w.labels, m.basis);
  EXPECT_EQ(w.weights.size(), static_cast<size_t>(s.plot_a.weights.cols()));
  EXPECT_NEAR(w.rate_hz, 120.0, 0.01);  // read from time_s, written with 6 decimals
  EXPECT_EQ(FirstLine(dir_ / "set" / e.head_pose), "frame,time_s,qw,qx,qy,qz,tx_mm,ty_mm,tz_mm");
  EXPECT_TRUE(fs::exists(dir_ / "set" / "pictures" / "contact_sheet.png"));
}

}  // namespace
}  // namespace facestudy::stimulus_set
