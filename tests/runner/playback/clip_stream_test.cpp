#include "runner/playback/clip_stream.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "facestudy/common/input_error.h"
#include "media/h264_writer.h"
#include "media/movie_reader.h"
#include "tests/temp_dir.h"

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

using PlaybackTest = test::TempDir;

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

// The presenter's textures take rows bottom-up: the same frame, dark on top and bright
// below, comes out in both row orders, each row's pixels the same (within 2 levels: the
// scaler's filter phases mirror), scaled or not.
TEST_F(PlaybackTest, ReaderGivesRowsBottomUpForOpenGL) {
  fs::create_directories(dir_);
  const fs::path clip = dir_ / "halves.mp4";
  video::H264Options o;
  o.width = 64, o.height = 48;
  {
    video::H264Mp4Writer w(clip, o);
    std::vector<uint8_t> rgb(static_cast<size_t>(o.width) * o.height * 3, 40);
    std::fill(rgb.begin() + static_cast<long>(rgb.size() / 2), rgb.end(), 200);
    w.Add(rgb);
    w.Finish();
  }
  // 36: not a whole number of swscale's 8-pixel vectors (a row's overrun must not reach
  // the next row in memory).
  for (const int out_w : {0, 36}) {
    const int w = out_w ? out_w : 64, h = out_w ? 26 : 48;
    video::MovieReader down(clip, video::MovieReader::Pixels::kBgra, out_w, out_w ? h : 0),
        up(clip, video::MovieReader::Pixels::kBgraBottomUp, out_w, out_w ? h : 0);
    std::vector<uint8_t> a, b;
    ASSERT_TRUE(down.Next(&a));
    ASSERT_TRUE(up.Next(&b));
    ASSERT_EQ(a.size(), static_cast<size_t>(w) * h * 4);
    ASSERT_EQ(b.size(), a.size());
    auto at = [&](const std::vector<uint8_t>& f, int y) {
      return f[(static_cast<size_t>(y) * w + 1) * 4];
    };
    EXPECT_LT(at(a, 1), 80) << "top-down: the first row is the dark top";
    EXPECT_GT(at(b, 1), 160) << "bottom-up: the first row is the bright bottom";
    int worst = 0;
    for (int y = 0; y < h; ++y)
      for (int i = 0; i < w * 4; ++i)
        worst = std::max(worst, std::abs(a[static_cast<size_t>(y * w * 4 + i)] -
                                         b[static_cast<size_t>((h - 1 - y) * w * 4 + i)]));
    EXPECT_LE(worst, 2) << "width " << w;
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

// A clip's buffers go back to its pool when it ends, and the next clip decodes into them.
TEST_F(PlaybackTest, FrameBuffersPassToTheNextClip) {
  const fs::path clip = MakeClip(dir_, 9);
  auto pool = std::make_shared<playback::FramePool>();
  std::vector<const uint8_t*> first;
  {
    playback::ClipStream s(clip, 0, 4, 0, 0, video::MovieReader::Pixels::kBgra, pool);
    for (int n = 0; n < 6; ++n) first.push_back(s.Pop().data());
  }
  std::vector<std::vector<uint8_t>> held;
  for (std::vector<uint8_t> b; !(b = pool->Take()).empty() || b.capacity() > 0;)
    held.push_back(std::move(b));
  EXPECT_EQ(held.size(), 6u) << "4 ring slots, the current frame and the decoder's";
  for (auto& b : held) {
    EXPECT_GE(b.capacity(), 64u * 48 * 4);
    pool->Give(std::move(b));
  }
  playback::ClipStream next(clip, 0, 4, 0, 0, video::MovieReader::Pixels::kBgra, pool);
  const uint8_t* p = next.Pop().data();
  EXPECT_NE(std::find(first.begin(), first.end(), p), first.end()) << "a recycled buffer";
  EXPECT_EQ(IndexOf(next.Pop(), 4), 1);
  EXPECT_TRUE(pool->Take().capacity() == 0) << "the new clip holds all six";
}

TEST_F(PlaybackTest, MissingOrBrokenMovieIsAnInputError) {
  EXPECT_THROW(playback::ClipStream(dir_ / "nope.mp4", 0), InputError);
  fs::create_directories(dir_);
  std::ofstream(dir_ / "junk.mp4") << "not a movie at all";
  EXPECT_THROW(playback::ClipStream(dir_ / "junk.mp4", 0), InputError);
}

}  // namespace
}  // namespace facestudy
