#include "runner/playback/clip_stream.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "facestudy/common/input_error.h"
#include "stimuli/video/h264_writer.h"
#include "stimuli/video/movie_reader.h"

namespace facestudy {
namespace {
namespace fs = std::filesystem;

// A clip whose frame k is uniformly grey at level 20 + 10 k (k < 20), so a decoded frame
// tells its index despite the codec's losses.
fs::path MakeClip(const fs::path& dir, int frames) {
  fs::create_directories(dir);
  const fs::path path = dir / "ramp.mp4";
  video::H264Options o;
  o.width = 64, o.height = 48;
  video::H264Mp4Writer w(path, o);
  for (int k = 0; k < frames; ++k)
    w.Add(std::vector<uint8_t>(static_cast<size_t>(o.width) * o.height * 3,
                               static_cast<uint8_t>(20 + 10 * k)));
  w.Finish();
  return path;
}

int IndexOf(const std::vector<uint8_t>& bgra, int channels) {
  double sum = 0;
  for (size_t i = 0; i < bgra.size(); i += static_cast<size_t>(channels)) sum += bgra[i];
  const double mean = sum / static_cast<double>(bgra.size() / static_cast<size_t>(channels));
  return static_cast<int>(std::lround((mean - 20) / 10));
}

class PlaybackTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("facestudy_playback_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PlaybackTest, ReaderRewindsToTheFirstFrame) {
  const fs::path clip = MakeClip(dir_, 7);
  video::MovieReader r(clip, video::MovieReader::Pixels::kBgra);
  EXPECT_EQ(r.width(), 64);
  EXPECT_EQ(r.height(), 48);
  std::vector<uint8_t> f;
  for (int pass = 0; pass < 2; ++pass) {
    for (int k = 0; k < 7; ++k) {
      ASSERT_TRUE(r.Next(&f)) << "pass " << pass << " frame " << k;
      EXPECT_EQ(f.size(), 64u * 48 * 4);
      EXPECT_EQ(IndexOf(f, 4), k);
    }
    EXPECT_FALSE(r.Next(&f));
    r.Rewind();
  }
}

TEST_F(PlaybackTest, LoopsWithAnExactWrap) {
  const fs::path clip = MakeClip(dir_, 9);
  playback::ClipStream whole(clip, 0, 4), shorter(clip, 5, 4);
  whole.WaitFilled(4);
  for (int n = 0; n < 9 * 3 + 4; ++n) {
    const auto& f = whole.Pop();
    EXPECT_EQ(whole.frame_index(), n % 9);
    EXPECT_EQ(IndexOf(f, 4), n % 9) << "pop " << n;
  }
  for (int n = 0; n < 5 * 3 + 2; ++n) {
    const auto& f = shorter.Pop();
    EXPECT_EQ(IndexOf(f, 4), n % 5) << "pop " << n;
  }
}

TEST_F(PlaybackTest, MissingOrBrokenMovieIsAnInputError) {
  EXPECT_THROW(playback::ClipStream(dir_ / "nope.mp4", 0), InputError);
  fs::create_directories(dir_);
  std::ofstream(dir_ / "junk.mp4") << "not a movie at all";
  EXPECT_THROW(playback::ClipStream(dir_ / "junk.mp4", 0), InputError);
}

}  // namespace
}  // namespace facestudy
