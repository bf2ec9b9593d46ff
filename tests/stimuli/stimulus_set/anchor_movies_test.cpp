// MUSHRA anchors: a real movie written here by the H.264 writer (a checkerboard of 2-pixel
// squares over a gradient that brightens each frame) made into each anchor; decoded again,
// each has the source's size and frame count; the quarter-resolution one keeps each
// frame's mean brightness and loses the checkerboard's detail; the frame-dropped one keeps
// the detail and holds every fourth frame four times. The manifest records an anchor
// under `anchors` with its digest; a second call makes nothing.
#include "stimuli/stimulus_set/anchor_movies.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "facestudy/formats/stimulus_manifest.h"
#include "media/h264_writer.h"
#include "media/movie_reader.h"
#include "stimuli/stimulus_set/catch_movies.h"
#include "tests/temp_dir.h"

namespace facestudy::stimulus_set {
namespace {
namespace fs = std::filesystem;

constexpr int kW = 96, kH = 64, kFrames = 12, kFps = 30;

class AnchorMoviesTest : public test::TempDir {
 protected:
  void SetUp() override {
    TempDir::SetUp();
    source_ = dir_ / "set" / "movies" / "ref" / "talk.mp4";
    fs::create_directories(source_.parent_path());
    video::H264Mp4Writer w(source_, {kW, kH, kFps, 12, "ultrafast", 1});
    for (int f = 0; f < kFrames; ++f) {
      std::vector<uint8_t> rgb(static_cast<size_t>(kW) * kH * 3);
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
          for (int c = 0; c < 3; ++c)
            rgb[(static_cast<size_t>(y) * kW + x) * 3 + c] =
                static_cast<uint8_t>(60 + 12 * f + (((x / 2) + (y / 2)) % 2 ? 60 : 0));
      w.Add(rgb);
    }
    w.Finish();
  }
  // Each frame's mean level and mean absolute difference between horizontal neighbours.
  static std::vector<std::pair<double, double>> Frames(const fs::path& path) {
    video::MovieReader r(path);
    EXPECT_EQ(r.width(), kW);
    EXPECT_EQ(r.height(), kH);
    std::vector<std::pair<double, double>> out;
    std::vector<uint8_t> rgb;
    while (r.Next(&rgb)) {
      double sum = 0, detail = 0;
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
          const size_t i = (static_cast<size_t>(y) * kW + x) * 3;
          sum += rgb[i];
          if (x > 0) detail += std::abs(rgb[i] - rgb[i - 3]);
        }
      out.push_back({sum / (kW * kH), detail / ((kW - 1) * kH)});
    }
    return out;
  }
  fs::path source_;
};

TEST_F(AnchorMoviesTest, AQuarterResolutionAnchorKeepsTheLevelsAndLosesTheDetail) {
  const fs::path out = dir_ / "set" / "anchors" / "q.mp4";
  WriteAnchor(source_, out, "quarter_resolution");
  const auto src = Frames(source_), anchor = Frames(out);
  ASSERT_EQ(anchor.size(), static_cast<size_t>(kFrames));
  for (int f = 0; f < kFrames; ++f) {
    EXPECT_NEAR(anchor[f].first, src[f].first, 4) << f;
    EXPECT_GT(src[f].second, 20) << f;     // the checkerboard's edges
    EXPECT_LT(anchor[f].second, 10) << f;  // gone at a quarter of the resolution
  }
}

TEST_F(AnchorMoviesTest, AFrameDropAnchorHoldsEveryFourthFrame) {
  const fs::path out = dir_ / "set" / "anchors" / "d.mp4";
  WriteAnchor(source_, out, "frame_drop");
  const auto src = Frames(source_), anchor = Frames(out);
  ASSERT_EQ(anchor.size(), static_cast<size_t>(kFrames));
  for (int f = 0; f < kFrames; ++f) {
    const int held = f - f % kAnchorFactor;
    EXPECT_NEAR(anchor[f].first, src[held].first, 3) << f;
    EXPECT_GT(anchor[f].second, 20) << f;  // the detail kept
    if (f != held) {
      EXPECT_GT(std::abs(anchor[f].first - src[f].first), 6) << f;
    }
  }
  EXPECT_THROW(WriteAnchor(source_, out, "lowpass"), std::invalid_argument);
}

TEST_F(AnchorMoviesTest, AnAnchorIsRecordedInTheManifestAndMadeOnce) {
  formats::StimulusManifest m;
  m.conditions = {"ref", "ours"};
  m.fps = kFps, m.width = kW, m.height = kH;
  formats::ManifestExpression e;
  e.name = "talk";
  e.movies = {{"ref", "movies/ref/talk.mp4"}, {"ours", "movies/ref/talk.mp4"}};
  m.expressions.push_back(e);
  formats::WriteStimulusManifest(m, dir_ / "set" / "manifest.json");
  const std::vector<FrozenMovie> want{
      {"movies/ref/talk.mp4", "anchors/talk_ref_frame_drop.mp4", "talk", "ref", 0, "frame_drop"}};
  const FrozenMoviesSummary made = MakeFrozenMovies(dir_ / "set", want, true);
  EXPECT_EQ(made.made, 1);
  EXPECT_EQ(made.BriefReport(),
            "MUSHRA anchors: 1 made (anchors/talk_ref_frame_drop.mp4), 0 already there");
  const formats::StimulusManifest back =
      formats::ReadStimulusManifest(dir_ / "set" / "manifest.json");
  EXPECT_EQ(back.expressions[0].anchors.at("frame_drop"), "anchors/talk_ref_frame_drop.mp4");
  EXPECT_EQ(back.expressions[0].sha256.count(formats::AnchorDigestKey("frame_drop")), 1u);
  EXPECT_EQ(MakeFrozenMovies(dir_ / "set", want, true).present, 1);
}

}  // namespace
}  // namespace facestudy::stimulus_set
