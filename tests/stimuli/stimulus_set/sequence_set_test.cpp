// BuildSequenceSet end to end on a template this test writes (an ellipsoid head in metres,
// as FLAME's is, of a topology no face model of facestudy has): two methods' vertex
// sequences of one utterance and its WAV become a set whose movies decode with their
// frames and carry the sound from frame 0, and whose manifest's lip vertex error equals
// the one computed here from the arrays written.

#include "stimuli/stimulus_set/sequence_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/npy.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "facestudy/formats/wav.h"
#include "media/audio_track.h"
#include "media/probe.h"
#include "tests/temp_dir.h"

namespace facestudy::stimulus_set {
namespace {

namespace fs = std::filesystem;

constexpr int kRings = 20, kSegments = 28, kFrames = 45;  // 1.5 s at 30 fps

// The ellipsoid's vertices (3 x V, m): 16 cm wide, 22 cm high, 18 cm deep.
Eigen::Matrix3Xd Ellipsoid() {
  Eigen::Matrix3Xd v(3, (kRings - 1) * kSegments + 2);
  int k = 0;
  v.col(k++) = Eigen::Vector3d(0, 0.11, 0);
  for (int r = 1; r < kRings; ++r)
    for (int s = 0; s < kSegments; ++s) {
      const double th = std::numbers::pi * r / kRings, ph = 2 * std::numbers::pi * s / kSegments;
      v.col(k++) = Eigen::Vector3d(0.08 * std::sin(th) * std::sin(ph), 0.11 * std::cos(th),
                                   0.09 * std::sin(th) * std::cos(ph));
    }
  v.col(k) = Eigen::Vector3d(0, -0.11, 0);
  return v;
}

void WritePly(const fs::path& path, const Eigen::Matrix3Xd& v) {
  std::vector<std::array<int, 3>> f;
  auto ring = [](int r, int s) { return 1 + (r - 1) * kSegments + (s % kSegments); };
  const int bottom = static_cast<int>(v.cols()) - 1;
  for (int s = 0; s < kSegments; ++s) {
    f.push_back({0, ring(1, s + 1), ring(1, s)});
    f.push_back({bottom, ring(kRings - 1, s), ring(kRings - 1, s + 1)});
    for (int r = 1; r + 1 < kRings; ++r) {
      f.push_back({ring(r, s), ring(r, s + 1), ring(r + 1, s + 1)});
      f.push_back({ring(r, s), ring(r + 1, s + 1), ring(r + 1, s)});
    }
  }
  std::ofstream out(path);
  out << "ply\nformat ascii 1.0\nelement vertex " << v.cols()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << f.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (Eigen::Index i = 0; i < v.cols(); ++i)
    out << v(0, i) << " " << v(1, i) << " " << v(2, i) << "\n";
  for (const auto& t : f) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

// The front lower vertices, the "mouth" that opens: z > 0.05 m and y < -0.02 m.
std::vector<int> Mouth(const Eigen::Matrix3Xd& v) {
  std::vector<int> lip;
  for (Eigen::Index i = 0; i < v.cols(); ++i)
    if (v(2, i) > 0.05 && v(1, i) < -0.02) lip.push_back(static_cast<int>(i));
  return lip;
}

// kFrames frames (T, V, 3, m): the mouth moving down by `amplitude_m` x sin, plus a
// per-vertex sideways offset `wobble_m` x (i mod 5) on the mouth.
formats::NpyArray Sequence(const Eigen::Matrix3Xd& v, const std::vector<int>& mouth,
                           double amplitude_m, double wobble_m) {
  formats::NpyArray a;
  a.shape = {kFrames, v.cols(), 3};
  a.values.resize(static_cast<size_t>(kFrames * v.cols() * 3));
  for (int t = 0; t < kFrames; ++t) {
    Eigen::Matrix3Xd f = v;
    for (int i : mouth) {
      f(1, i) -= amplitude_m * std::sin(2 * std::numbers::pi * t / 15.0);
      f(0, i) += wobble_m * (i % 5);
    }
    for (Eigen::Index i = 0; i < v.cols(); ++i)
      for (int c = 0; c < 3; ++c)
        a.values[static_cast<size_t>((t * v.cols() + i) * 3 + c)] = f(c, i);
  }
  return a;
}

class SequenceSet_ : public test::TempDir {
 protected:
  void SetUp() override {
    test::TempDir::SetUp();
    v_ = Ellipsoid();
    mouth_ = Mouth(v_);
    WritePly(dir_ / "head.ply", v_);
    fs::create_directories(dir_ / "seq" / "truth");
    fs::create_directories(dir_ / "seq" / "ours");
    truth_ = Sequence(v_, mouth_, 0.006, 0);
    ours_ = Sequence(v_, mouth_, 0.004, 0.0005);
    formats::WriteNpy(dir_ / "seq" / "truth" / "hello.npy", truth_, formats::NpyFloat::kFloat64);
    formats::WriteNpy(dir_ / "seq" / "ours" / "hello.npy", ours_, formats::NpyFloat::kFloat32);
    std::ofstream lips(dir_ / "lips.txt");
    for (int i : mouth_) lips << i << "\n";
    audio::Audio tone;
    tone.rate_hz = 48000;
    tone.channels.assign(1, std::vector<float>(72000));  // 1.5 s
    for (size_t i = 0; i < tone.channels[0].size(); ++i)
      tone.channels[0][i] =
          static_cast<float>(0.2 * std::sin(2 * std::numbers::pi * 220 * i / 48e3));
    formats::WriteWav(dir_ / "seq" / "hello.wav", tone, formats::WavSampleFormat::kPcm16);
  }
  SequenceSetOptions Options() const {
    SequenceSetOptions o;
    o.sequences = dir_ / "seq", o.template_mesh = dir_ / "head.ply", o.fps = 30;
    o.unit = LengthUnit::kM, o.truth = "truth", o.lip_vertices = dir_ / "lips.txt";
    o.quiet = true, o.render_threads = 2;
    return o;
  }
  std::optional<StimulusSetSummary> Build(const SequenceSetOptions& o) {
    try {
      return BuildSequenceSet(o, dir_ / "set");
    } catch (const InputError& e) {
      if (std::string(e.what()).find("no EGL display") != std::string::npos) return std::nullopt;
      throw;
    }
  }
  Eigen::Matrix3Xd v_;
  std::vector<int> mouth_;
  formats::NpyArray truth_, ours_;
};

// LVE computed from the written arrays (ours as float32 rounds it), in mm.
double IndependentLve(const formats::NpyArray& p, const formats::NpyArray& t,
                      const std::vector<int>& lip, int64_t v) {
  double sum = 0;
  for (int f = 0; f < kFrames; ++f) {
    double worst = 0;
    for (int i : lip) {
      double d2 = 0;
      for (int c = 0; c < 3; ++c) {
        const size_t at = static_cast<size_t>((f * v + i) * 3 + c);
        const double a = static_cast<double>(static_cast<float>(p.values[at]));
        d2 += (a - t.values[at]) * (a - t.values[at]) * 1e6;
      }
      worst = std::max(worst, std::sqrt(d2));
    }
    sum += worst;
  }
  return sum / kFrames;
}

TEST_F(SequenceSet_, TwoMethodsRenderWithTheirSoundAndTheLipVertexErrorOfThePapers) {
  ASSERT_GT(mouth_.size(), 10u);
  const std::optional<StimulusSetSummary> built = Build(Options());
  if (!built) GTEST_SKIP() << "no EGL display on this machine";
  EXPECT_EQ(built->movies, 2);
  EXPECT_NE(built->BriefReport().find("1 utterances, 2 movies"), std::string::npos)
      << built->BriefReport();
  const formats::StimulusManifest m = formats::ReadStimulusManifest(dir_ / "set" / "manifest.json");
  EXPECT_EQ(m.conditions, (std::vector<std::string>{"ours", "truth"}));
  ASSERT_EQ(m.expressions.size(), 1u);
  const formats::ManifestExpression& e = m.expressions[0];
  EXPECT_EQ(e.name, "hello");
  EXPECT_EQ(e.frames, kFrames);
  for (const std::string c : {"ours", "truth"}) {
    const fs::path movie = dir_ / "set" / e.Movie(c);
    const video::MovieInfo info = video::ProbeMovie(movie);
    EXPECT_EQ(info.frames, kFrames) << c;
    EXPECT_EQ(info.width, 480);
    const std::optional<video::AudioStreamInfo> a = video::ProbeAudio(movie);
    ASSERT_TRUE(a) << c << " has no sound";
    EXPECT_NEAR(a->start_s, 0.0, 1e-3) << c;
    EXPECT_EQ(e.audio.at(c).rate_hz, 48000);
    EXPECT_GT(e.face_coverage_start.at(c), 0.3);
  }
  const double lve = IndependentLve(ours_, truth_, mouth_, v_.cols());
  EXPECT_GT(lve, 1.0);  // the methods differ by millimetres
  EXPECT_NEAR(e.condition_covariates.at("lip_vertex_error_mm").at("ours"), lve, 1e-6);
  EXPECT_DOUBLE_EQ(e.condition_covariates.at("lip_vertex_error_mm").at("truth"), 0.0);
  EXPECT_GT(e.condition_covariates.at("lip_vertex_error_mm2").at("ours"), lve);
  EXPECT_TRUE(fs::exists(dir_ / "set" / "pictures" / "hello_ours_filmstrip.png"));
}

// The motion blur draws a frame once where nothing moves and every sub-frame where the
// mouth moves pixels in it: a still method's 45 frames take 45 pictures, the moving
// truth's most of its 180 sub-frames.
TEST_F(SequenceSet_, AStillSequenceIsDrawnOnceAFrame) {
  formats::WriteNpy(dir_ / "seq" / "ours" / "hello.npy", Sequence(v_, mouth_, 0, 0),
                    formats::NpyFloat::kFloat32);
  SequenceSetOptions o = Options();
  o.truth.clear(), o.lip_vertices.clear();
  const std::optional<StimulusSetSummary> built = Build(o);
  if (!built) GTEST_SKIP() << "no EGL display on this machine";
  EXPECT_EQ(built->subframes, 2 * 4 * kFrames);
  EXPECT_GT(built->pictures_drawn, 2 * kFrames);  // the truth: more than once a frame
  EXPECT_LT(built->pictures_drawn, built->subframes);
}

TEST_F(SequenceSet_, BadInputIsRefusedNamingTheFileAndNothingIsWritten) {
  auto refused = [&](const SequenceSetOptions& o, const std::string& file,
                     const std::string& words) {
    try {
      BuildSequenceSet(o, dir_ / "set");
      ADD_FAILURE() << "accepted; wanted: " << words;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir_ / "set"));
  };
  // A method without the utterance the other has.
  fs::create_directories(dir_ / "seq" / "other");
  formats::WriteNpy(dir_ / "seq" / "other" / "bye.npy", ours_, formats::NpyFloat::kFloat32);
  refused(Options(), "other has", "has no bye.npy");
  fs::remove_all(dir_ / "seq" / "other");
  // A vertex count other than the template's.
  formats::NpyArray short_ = ours_;
  short_.shape = {kFrames, v_.cols() - 1, 3};
  short_.values.resize(static_cast<size_t>(kFrames * (v_.cols() - 1) * 3));
  formats::WriteNpy(dir_ / "seq" / "ours" / "hello.npy", short_, formats::NpyFloat::kFloat32);
  refused(Options(), "ours/hello.npy", "vertices per frame");
  // A truth that is no method folder.
  SequenceSetOptions o = Options();
  o.truth = "gt";
  refused(o, "truth", "gt is not a method folder");
}

}  // namespace
}  // namespace facestudy::stimulus_set
