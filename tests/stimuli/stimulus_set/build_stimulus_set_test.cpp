// BuildStimulusSet end to end on the built-in actors, one take only (happy.c3d, as
// tests/cli/cli_test.sh makes its two-take folder): the manifest's values, the files it
// names, and the weights and head pose CSVs beside the movies.

#include "stimuli/stimulus_set/stimulus_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "facestudy/formats/wav.h"
#include "facestudy/formats/weights_table.h"
#include "media/audio_track.h"
#include "stimuli/actors/dataset.h"
#include "stimuli/actors/face_model_input.h"
#include "stimuli/stimulus_set/take_sound.h"
#include "tests/temp_dir.h"

namespace facestudy::stimulus_set {
namespace {

namespace fs = std::filesystem;
// The built-in actors written into the test's folder, and a set built there ("set"); the
// set is nullopt where the machine has no EGL display (the test then skips).
class BuildStimulusSet_ : public test::TempDir {
 protected:
  StimulusSetOptions Actors() {
    actors::ActorDatasetOptions ao;
    ao.quiet = true;
    actors::WriteActorDataset(dir_ / "actors", ao);
    return ActorsStimulusOptions(dir_ / "actors");
  }
  std::optional<StimulusSetSummary> Build(StimulusSetOptions o) {
    o.quiet = true;
    o.render_threads = 2;
    try {
      return BuildStimulusSet(o, dir_ / "set");
    } catch (const InputError& e) {
      if (std::string(e.what()).find("no EGL display") != std::string::npos) return std::nullopt;
      throw;
    }
  }
};

std::string FirstLine(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST_F(BuildStimulusSet_, OneBuiltInTakeGivesItsManifestAndFiles) {
  StimulusSetOptions o = Actors();
  fs::create_directories(dir_ / "one");
  fs::copy_file(o.takes / "happy.c3d", dir_ / "one" / "happy.c3d");
  o.takes = dir_ / "one";
  const std::optional<StimulusSetSummary> built = Build(o);
  if (!built) GTEST_SKIP() << "no EGL display on this machine";
  const StimulusSetSummary& s = *built;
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

// A WAV beside the take (happy.wav, a 440 Hz tone 1 s shorter than the take): both
// techniques' movies carry it from frame 0, padded with silence to the pictures' end, and
// that is said; the manifest records it per technique.
TEST_F(BuildStimulusSet_, ATakesWavPlaysInEveryTechniquesMovie) {
  StimulusSetOptions o = Actors();
  fs::create_directories(dir_ / "one");
  fs::copy_file(o.takes / "happy.c3d", dir_ / "one" / "happy.c3d");
  audio::Audio tone;
  tone.rate_hz = 44100;  // resampled to 48 kHz, and said
  tone.channels.assign(1, std::vector<float>(44100));
  for (size_t i = 0; i < tone.channels[0].size(); ++i)
    tone.channels[0][i] =
        static_cast<float>(0.2 * std::sin(2 * std::numbers::pi * 440 * i / 44100.0));
  formats::WriteWav(dir_ / "one" / "HAPPY.WAV", tone, formats::WavSampleFormat::kPcm16);
  EXPECT_EQ(TakeSoundFile(dir_ / "one" / "happy.c3d"), dir_ / "one" / "HAPPY.WAV");
  o.takes = dir_ / "one";
  const std::optional<StimulusSetSummary> built = Build(o);
  if (!built) GTEST_SKIP() << "no EGL display on this machine";
  const StimulusSetSummary& s = *built;
  EXPECT_NE(s.BriefReport().find("\nsound: 1 of the takes brought theirs"), std::string::npos);
  int resampled = 0, padded = 0;
  for (const std::string& w : s.warnings) {
    resampled += w.rfind("HAPPY.WAV: resampled from 44100 Hz to 48000 Hz", 0) == 0;
    padded += w.rfind("HAPPY.WAV: sound is ", 0) == 0 &&
              w.find(" shorter than the pictures: padded with silence") != w.npos;
  }
  EXPECT_EQ(resampled, 1);
  EXPECT_EQ(padded, 1);
  const formats::StimulusManifest m = formats::ReadStimulusManifest(dir_ / "set" / "manifest.json");
  const formats::ManifestExpression& e = m.expressions.at(0);
  for (const char* t : {"A", "B"}) {
    const formats::ManifestAudio& a = e.audio.at(t);
    EXPECT_EQ(a.codec, "aac");
    EXPECT_EQ(a.rate_hz, 48000);
    EXPECT_EQ(a.channels, 1);
    EXPECT_NEAR(a.duration_s, e.duration_s, 1e-9);
    const std::optional<video::AudioStreamInfo> info = video::ProbeAudio(dir_ / "set" / e.Movie(t));
    ASSERT_TRUE(info) << t;
    EXPECT_NEAR(info->start_s, 0.0, 0.001) << t;
    EXPECT_NEAR(info->duration_s, e.duration_s, 1.0 / 30) << t;
    // The tone in its first second, silence after it.
    const audio::Audio back = video::DecodeAudio(dir_ / "set" / e.Movie(t));
    double first = 0, last = 0;
    for (size_t i = 12000; i < 36000; ++i)
      first = std::max(first, double{std::abs(back.channels[0][i])});
    for (size_t i = 52000; i < 60000 && i < back.frames(); ++i)
      last = std::max(last, double{std::abs(back.channels[0][i])});
    EXPECT_NEAR(first, 0.2, 0.03) << t;
    EXPECT_LT(last, 0.01) << t;
  }
}

// A Live Link Face take whose JawOpen is 0.35 throughout, in a folder of captures with no
// marker basis: technique A drives the face's own shapes (AU26 and AU27 both, the face's
// jaw drop and mouth stretch), so the mouth opens 35 % of the way of the face's full
// jaw-open shape (AU27, jawOpen at 1 in the FACS table), within 5 points; the 20-AU
// marker basis, which lacks AU27, kept only AU26's share of it.
TEST_F(BuildStimulusSet_, ACaptureDrivesTheFacesOwnShapesWithoutABasis) {
  StimulusSetOptions o = Actors();
  o.basis.clear();
  o.ground_truth.clear();
  fs::create_directories(dir_ / "captures");
  {
    std::ofstream csv(dir_ / "captures" / "speech.csv");
    csv << "Timecode,BlendShapeCount,JawOpen,HeadYaw,HeadPitch,HeadRoll\n";
    for (int f = 0; f < 60; ++f) {
      char tc[32];
      std::snprintf(tc, sizeof tc, "00:00:%02d:%02d.000", f / 30, f % 30);
      csv << tc << ",61,0.35,0,0,0\n";
    }
  }
  o.takes = dir_ / "captures";
  const std::optional<StimulusSetSummary> built = Build(o);
  if (!built) GTEST_SKIP() << "no EGL display on this machine";
  const formats::StimulusManifest m = formats::ReadStimulusManifest(dir_ / "set" / "manifest.json");
  ASSERT_EQ(m.expressions.size(), 1u);
  const formats::WeightsTable w =
      formats::ReadWeightsCsv(dir_ / "set" / m.expressions[0].weights.at("A"));
  EXPECT_NE(std::find(w.labels.begin(), w.labels.end(), "AU27"), w.labels.end());
  EXPECT_NE(std::find(w.labels.begin(), w.labels.end(), "AU26"), w.labels.end());
  const model::BlendshapeModel face = actors::ReadFaceModel(o.model, o.model_units);
  const int full = face.Find("AU27");
  ASSERT_GE(full, 0);
  Eigen::Matrix3Xd posed = Eigen::Matrix3Xd::Zero(3, face.neutral.vertex_count());
  const std::vector<double>& frame = w.weights[w.weights.size() / 2];
  for (size_t k = 0; k < w.labels.size(); ++k)
    posed += frame[k] * face.deltas[static_cast<size_t>(face.Find(w.labels[k]))];
  const Eigen::Matrix3Xd& jaw = face.deltas[static_cast<size_t>(full)];
  const double opened = (posed.array() * jaw.array()).sum() / jaw.squaredNorm();
  std::printf("[ jaw ] JawOpen 0.35 opens the mouth %.3f of the face's full jaw-open shape\n",
              opened);
  EXPECT_NEAR(opened, 0.35, 0.05);
}

// An OpenFace take whose head moves 150 mm to the side in its first second: the face
// reaches the frame's border, and the set is rendered all the same, the take warned about
// and recorded; a set is never thrown away for one take.
// Two OpenFace takes: "turn" moves 145 mm sideways in 1 s, "still" does not move.
StimulusSetOptions WithTurnAndStill(StimulusSetOptions o, const fs::path& dir) {
  o.basis.clear();
  o.ground_truth.clear();
  fs::create_directories(dir);
  for (const char* name : {"turn", "still"}) {
    std::ofstream csv(dir / (std::string(name) + ".csv"));
    csv << "frame, timestamp, confidence, success, pose_Tx, pose_Ty, pose_Tz, pose_Rx, pose_Ry, "
           "pose_Rz, AU12_r\n";
    const double mm_per_frame = std::string(name) == "turn" ? 5.0 : 0.0;
    for (int f = 0; f < 30; ++f)
      csv << f + 1 << ", " << f / 30.0 << ", 0.98, 1, " << mm_per_frame * f
          << ", 0, 600, 0, 0, 0, 2.5\n";
  }
  o.takes = dir;
  return o;
}

TEST_F(BuildStimulusSet_, ATakeThatTouchesTheBorderIsRenderedWarnedAndRecorded) {
  const std::optional<StimulusSetSummary> built =
      Build(WithTurnAndStill(Actors(), dir_ / "captures"));
  if (!built) GTEST_SKIP() << "no EGL display on this machine";
  const StimulusSetSummary& s = *built;
  bool warned = false;
  for (const std::string& w : s.warnings)
    warned |= w.rfind("turn.csv: the face touches the frame border in turn", 0) == 0 &&
              w.find("--framing per-take") != std::string::npos;
  EXPECT_TRUE(warned);
  const formats::StimulusManifest m = formats::ReadStimulusManifest(dir_ / "set" / "manifest.json");
  ASSERT_EQ(m.expressions.size(), 2u);  // the rest of the set too
  for (const formats::ManifestExpression& e : m.expressions) {
    EXPECT_EQ(e.touches_border, e.name == "turn") << e.name;
    EXPECT_EQ(e.covariates.count("framing_scale"), 0u);  // one camera: nothing to record
    EXPECT_GT(fs::file_size(dir_ / "set" / e.Movie("A")), 1000u);
  }
}

// --framing per-take: the turning take's camera moves back until the face stays inside the
// frame over all its frames, and its face scale is recorded; the still take keeps the
// set's camera (scale 1) and its first frame's coverage.
TEST_F(BuildStimulusSet_, PerTakeFramingKeepsAMovingFaceInsideTheFrame) {
  StimulusSetOptions o = WithTurnAndStill(Actors(), dir_ / "captures");
  o.framing = Framing::kPerTake;
  const std::optional<StimulusSetSummary> built = Build(o);
  if (!built) GTEST_SKIP() << "no EGL display on this machine";
  for (const std::string& w : built->warnings)
    EXPECT_EQ(w.find("touches the frame border"), std::string::npos) << w;
  const formats::StimulusManifest m = formats::ReadStimulusManifest(dir_ / "set" / "manifest.json");
  ASSERT_EQ(m.expressions.size(), 2u);
  const formats::ManifestExpression* turn = m.Find("turn");
  const formats::ManifestExpression* still = m.Find("still");
  ASSERT_TRUE(turn && still);
  EXPECT_FALSE(turn->touches_border);
  EXPECT_LT(turn->covariates.at("framing_scale"), 0.9);
  EXPECT_GT(turn->covariates.at("framing_scale"), 0.3);
  EXPECT_DOUBLE_EQ(still->covariates.at("framing_scale"), 1.0);
  EXPECT_NEAR(still->face_coverage_start.at("A"), 0.5, 0.03);
  // Coverage falls as the square of the scale, within the 2 % the framing allows.
  EXPECT_NEAR(
      turn->face_coverage_start.at("A"),
      still->face_coverage_start.at("A") * std::pow(turn->covariates.at("framing_scale"), 2), 0.03);
}

}  // namespace
}  // namespace facestudy::stimulus_set
