// The refreshes per movie frame: exact for a rate that is a multiple of the movie's (the
// lab's protocol rates), rounded for a measured browser rate, never below one.
#include "runner/session/refreshes_per_movie_frame.h"

#include <gtest/gtest.h>

namespace facestudy::session {
namespace {

TEST(RefreshesPerMovieFrame, AMultipleOfTheMovieRateGivesTheQuotient) {
  EXPECT_EQ(RefreshesPerMovieFrame(60, 30), 2);
  EXPECT_EQ(RefreshesPerMovieFrame(90, 30), 3);
  EXPECT_EQ(RefreshesPerMovieFrame(120, 24), 5);
  EXPECT_EQ(RefreshesPerMovieFrame(30, 30), 1);
}

TEST(RefreshesPerMovieFrame, AMeasuredRateIsRoundedToTheNearestHold) {
  EXPECT_EQ(RefreshesPerMovieFrame(1000 / 16.7, 30), 2);  // 59.88 Hz, as a browser measures
  EXPECT_EQ(RefreshesPerMovieFrame(144, 30), 5);          // 4.8: shown at 28.8 fps
  EXPECT_EQ(RefreshesPerMovieFrame(75, 30), 3);           // 2.5 rounds up
  EXPECT_EQ(RefreshesPerMovieFrame(74.9, 30), 2);
  EXPECT_EQ(RefreshesPerMovieFrame(165, 25), 7);  // 6.6
}

TEST(RefreshesPerMovieFrame, ADisplaySlowerThanTheMovieHoldsEachFrameOnce) {
  EXPECT_EQ(RefreshesPerMovieFrame(24, 30), 1);
  EXPECT_EQ(RefreshesPerMovieFrame(10, 60), 1);  // 0.17 would round to 0
}

}  // namespace
}  // namespace facestudy::session
