// The H.264/MP4 writer: encoded frames decode back at the same size, rate and quality,
// nothing is under the final name before Finish(), and an unwritable folder is bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "facestudy/common/input_error.h"
#include "media/h264_writer.h"
#include "media/probe.h"
#include "tests/temp_dir.h"

namespace facestudy {
namespace {
namespace fs = std::filesystem;

double Psnr(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  double se = 0;
  for (size_t i = 0; i < a.size(); ++i) se += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
  const double mse = se / static_cast<double>(a.size());
  return mse == 0 ? 99 : 10 * std::log10(255.0 * 255.0 / mse);
}

TEST(H264Mp4Writer, EncodeThenDecodeKeepsFramesAndQuality) {
  const fs::path path = test::TempPath("video.mp4");
  video::H264Options o;
  std::vector<std::vector<uint8_t>> frames;
  for (int i = 0; i < 45; ++i) {
    std::vector<uint8_t> rgb(480 * 640 * 3);
    for (size_t k = 0; k < rgb.size(); ++k)  // a gradient moving 3 pixels a frame
      rgb[k] = static_cast<uint8_t>((k / 3 % 480 + i * 3) % 256 / 2 + 60);
    frames.push_back(rgb);
  }
  {
    video::H264Mp4Writer w(path, o);
    for (const auto& f : frames) w.Add(f);
    EXPECT_FALSE(fs::exists(path));  // nothing under the final name until Finish()
    w.Finish();
  }
  std::vector<std::vector<uint8_t>> decoded;
  const video::MovieInfo info = video::ProbeMovie(path, &decoded);
  EXPECT_EQ(info.frames, 45);
  EXPECT_EQ(info.width, 480);
  EXPECT_EQ(info.height, 640);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_NEAR(info.fps, 30.0, 1e-9);
  EXPECT_TRUE(info.faststart);
  ASSERT_EQ(decoded.size(), frames.size());
  double worst = 99;
  for (size_t i = 0; i < frames.size(); ++i) worst = std::min(worst, Psnr(frames[i], decoded[i]));
  EXPECT_GE(worst, 40.0);
  fs::remove(path);
}

TEST(H264Mp4Writer, UnwritableFolderIsBadInput) {
  EXPECT_THROW(video::H264Mp4Writer("/proc/facestudy/x.mp4", {}), InputError);
}

}  // namespace
}  // namespace facestudy
