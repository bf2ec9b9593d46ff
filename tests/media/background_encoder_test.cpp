// The encoder thread: frames queued from the caller's thread come out of the movie in
// order and intact (decoded again), a wrong frame size comes back to the caller, and an
// encoder destroyed without Finish leaves no movie. Run under ThreadSanitizer by
// scripts/sanitize.sh and ctest's sanitize.threads.
#include "media/background_encoder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "media/movie_reader.h"
#include "tests/temp_dir.h"

namespace facestudy::video {
namespace {

namespace fs = std::filesystem;

fs::path TempMovie(const char* name) {
  return test::TempPath(std::string("encoder_") + name + ".mp4");
}

TEST(BackgroundEncoder, FramesQueuedFromTheCallerComeOutInOrder) {
  const fs::path path = TempMovie("order");
  const H264Options o{64, 48, 30, 10, "ultrafast", 1};
  {
    BackgroundEncoder enc(path, o);
    for (int f = 0; f < 24; ++f)  // more than the queue holds: Add waits for the thread
      enc.Add(std::vector<uint8_t>(64 * 48 * 3, static_cast<uint8_t>(10 * f)));
    enc.Finish();
    // The thread's encoding time is measured: more than nothing, less than the test's life.
    EXPECT_GT(enc.seconds(), 0.0);
    EXPECT_LT(enc.seconds(), 60.0);
  }
  MovieReader r(path);
  std::vector<uint8_t> rgb;
  int f = 0;
  for (; r.Next(&rgb); ++f) {
    double mean = 0;
    for (const uint8_t v : rgb) mean += v;
    mean /= static_cast<double>(rgb.size());
    EXPECT_NEAR(mean, 10.0 * f, 3.0) << "frame " << f;
  }
  EXPECT_EQ(f, 24);
  fs::remove(path);
}

TEST(BackgroundEncoder, AFrameOfTheWrongSizeIsReportedToTheCaller) {
  const fs::path path = TempMovie("size");
  BackgroundEncoder enc(path, {64, 48, 30, 10, "ultrafast", 1});
  enc.Add(std::vector<uint8_t>(64 * 48 * 3, 0));
  EXPECT_THROW(
      {
        for (int i = 0; i < 8; ++i) enc.Add(std::vector<uint8_t>(10, 0));
        enc.Finish();
      },
      std::logic_error);
}

TEST(BackgroundEncoder, DestroyedUnfinishedItLeavesNoMovie) {
  const fs::path path = TempMovie("unfinished");
  {
    BackgroundEncoder enc(path, {64, 48, 30, 10, "ultrafast", 1});
    for (int f = 0; f < 6; ++f) enc.Add(std::vector<uint8_t>(64 * 48 * 3, 128));
  }
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace facestudy::video
