// The catch trials' frozen movies: a real movie written here by the H.264 writer is frozen
// on its first frame; decoded again, every frame is the source's first (within the
// codec's tolerance) and none is a later one, at the source's size, rate and frame count;
// the manifest records it with its digest, a second call makes nothing, and a copy that
// is not the recorded one is made again.
#include "stimuli/stimulus_set/catch_movies.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "media/file_digest.h"
#include "media/h264_writer.h"
#include "media/probe.h"
#include "tests/temp_dir.h"

namespace facestudy::stimulus_set {
namespace {
namespace fs = std::filesystem;

constexpr int kW = 64, kH = 48, kFrames = 7, kFps = 25;

class CatchMoviesTest : public test::TempDir {
 protected:
  void SetUp() override {
    TempDir::SetUp();
    set_ = dir_ / "set";
    Movie("movies/ours/happy.mp4"), Movie("movies/base/happy.mp4");
    formats::StimulusManifest m;
    m.conditions = {"ours", "base"};
    m.fps = kFps, m.width = kW, m.height = kH;
    formats::ManifestExpression e;
    e.name = "happy";
    e.movies = {{"ours", "movies/ours/happy.mp4"}, {"base", "movies/base/happy.mp4"}};
    e.frames = kFrames;
    m.expressions.push_back(e);
    formats::WriteStimulusManifest(m, set_ / "manifest.json");
  }
  // kFrames frames of kW x kH at kFps: a diagonal gradient that brightens by 25 levels a
  // frame, so that a later frame is far from the first.
  void Movie(const std::string& rel) {
    fs::create_directories((set_ / rel).parent_path());
    video::H264Mp4Writer w(set_ / rel, {kW, kH, kFps, 16, "ultrafast", 1});
    for (int f = 0; f < kFrames; ++f) {
      std::vector<uint8_t> rgb(static_cast<size_t>(kW) * kH * 3);
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
          for (int c = 0; c < 3; ++c)
            rgb[(static_cast<size_t>(y) * kW + x) * 3 + c] =
                static_cast<uint8_t>(20 + x + y + 25 * f + 10 * c);
      w.Add(rgb);
    }
    w.Finish();
  }
  static FrozenMovie Wanted() {
    return {"movies/ours/happy.mp4", "catch/happy_ours_frozen.mp4", "happy", "ours"};
  }
  // Mean and largest absolute difference of two frames of one size.
  static void Difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, double* mean,
                         int* largest) {
    double sum = 0;
    *largest = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      const int d = std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
      sum += d, *largest = std::max(*largest, d);
    }
    *mean = sum / static_cast<double>(a.size());
  }
  fs::path set_;
};

TEST_F(CatchMoviesTest, EveryFrameOfTheFrozenMovieIsTheSourcesFirst) {
  const FrozenMoviesSummary s = MakeFrozenMovies(set_, {Wanted()}, true);
  EXPECT_EQ(s.made, 1);
  EXPECT_EQ(s.present, 0);
  EXPECT_EQ(s.written, (std::vector<std::string>{"catch/happy_ours_frozen.mp4"}));
  std::vector<std::vector<uint8_t>> source, frozen;
  video::ProbeMovie(set_ / "movies/ours/happy.mp4", &source);
  const video::MovieInfo info = video::ProbeMovie(set_ / "catch/happy_ours_frozen.mp4", &frozen);
  EXPECT_EQ(info.frames, kFrames);
  EXPECT_NEAR(info.fps, kFps, 1e-6);
  EXPECT_EQ(info.width, kW);
  EXPECT_EQ(info.height, kH);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_TRUE(info.faststart);  // a browser can play it
  ASSERT_EQ(frozen.size(), source.size());
  for (size_t f = 0; f < frozen.size(); ++f) {
    double mean = 0;
    int largest = 0;
    Difference(frozen[f], source[0], &mean, &largest);
    EXPECT_LT(mean, 1.5) << "frame " << f;
    EXPECT_LE(largest, 12) << "frame " << f;
    if (f == 0) continue;
    Difference(frozen[f], source[f], &mean, &largest);  // not the source's own frame f
    EXPECT_GT(mean, 20.0) << "frame " << f;
  }
  const formats::StimulusManifest m = formats::ReadStimulusManifest(set_ / "manifest.json");
  const formats::ManifestExpression& e = m.expressions.at(0);
  EXPECT_EQ(e.frozen.at("ours"), "catch/happy_ours_frozen.mp4");
  EXPECT_EQ(e.sha256.at("frozen:ours"), video::FileSha256Hex(set_ / "catch/happy_ours_frozen.mp4"));
  EXPECT_EQ(e.frozen.count("base"), 0u);
  EXPECT_EQ(e.Movie("base"), "movies/base/happy.mp4");  // the rest of the manifest kept
  EXPECT_EQ(e.frames, kFrames);
}

TEST_F(CatchMoviesTest, ASecondCallMakesNothingAndAChangedCopyIsMadeAgain) {
  MakeFrozenMovies(set_, {Wanted()}, true);
  const fs::path target = set_ / "catch/happy_ours_frozen.mp4";
  const std::string digest = video::FileSha256Hex(target);
  const auto written = fs::last_write_time(target);
  FrozenMoviesSummary s = MakeFrozenMovies(set_, {Wanted(), Wanted()}, true);
  EXPECT_EQ(s.made, 0);
  EXPECT_EQ(s.present, 1);  // listed twice, counted once
  EXPECT_TRUE(s.written.empty());
  EXPECT_EQ(fs::last_write_time(target), written);
  EXPECT_EQ(s.BriefReport(), "frozen catch movies: 0 made, 1 already there");
  // A copy that is not the recorded one (replaced by hand): made again, recorded again.
  fs::copy_file(set_ / "movies/base/happy.mp4", target, fs::copy_options::overwrite_existing);
  s = MakeFrozenMovies(set_, {Wanted()}, true);
  EXPECT_EQ(s.made, 1);
  EXPECT_EQ(video::FileSha256Hex(target), digest);  // the same bytes: x264 is deterministic
  EXPECT_EQ(
      formats::ReadStimulusManifest(set_ / "manifest.json").expressions[0].sha256.at("frozen:ours"),
      digest);
  EXPECT_EQ(s.BriefReport(),
            "frozen catch movies: 1 made (catch/happy_ours_frozen.mp4), 0 "
            "already there");
  // Removed: made again.
  fs::remove(target);
  EXPECT_EQ(MakeFrozenMovies(set_, {Wanted()}, true).made, 1);
  EXPECT_TRUE(fs::exists(target));
}

TEST_F(CatchMoviesTest, AWishTheSetCannotGrantIsRefusedBeforeAnythingIsWritten) {
  auto error = [&](const FrozenMovie& bad) {
    try {
      MakeFrozenMovies(set_, {Wanted(), bad}, true);
    } catch (const InputError& e) {
      EXPECT_FALSE(fs::exists(set_ / "catch")) << "a refused call wrote a movie";
      return std::string(e.what());
    }
    ADD_FAILURE() << "no InputError";
    return std::string();
  };
  std::string e = error({"movies/ours/sad.mp4", "catch/sad_ours_frozen.mp4", "sad", "ours"});
  EXPECT_NE(e.find("manifest.json: has no item 'sad'"), std::string::npos) << e;
  e = error({"movies/ours/happy.mp4", "catch/x.mp4", "happy", "lowres"});
  EXPECT_NE(e.find("item 'happy' has no movie in condition 'lowres'"), std::string::npos) << e;
  e = error({"movies/ours/happy.mp4", "../outside.mp4", "happy", "base"});
  EXPECT_NE(e.find("the frozen movie '../outside.mp4' leads out of"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir_ / "outside.mp4"));
}

}  // namespace
}  // namespace facestudy::stimulus_set
