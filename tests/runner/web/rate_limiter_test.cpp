// The rate limiter on a clock the test moves: bursts, refill, the bounded table.
#include "runner/web/rate_limiter.h"

#include <gtest/gtest.h>

#include <chrono>

namespace facestudy::web {
namespace {

struct FakeClock {
  std::chrono::steady_clock::time_point now{};
  SteadyClock Fn() {
    return [this] { return now; };
  }
  void Advance(double seconds) {
    now += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(seconds));
  }
};

TEST(RateLimiter, AllowsTheBurstThenRefusesUntilTheBucketRefills) {
  FakeClock clock;
  RateLimiter r(2, 5, 100, clock.Fn());
  int allowed = 0;
  for (int i = 0; i < 20; ++i) allowed += r.Allow("a") ? 1 : 0;
  EXPECT_EQ(allowed, 5);
  EXPECT_TRUE(r.Allow("b"));  // another key has its own bucket
  clock.Advance(0.49);        // 0.98 tokens: still none whole
  EXPECT_FALSE(r.Allow("a"));
  clock.Advance(0.02);
  EXPECT_TRUE(r.Allow("a"));
  EXPECT_FALSE(r.Allow("a"));
  clock.Advance(100);  // refills to the burst, not beyond
  allowed = 0;
  for (int i = 0; i < 20; ++i) allowed += r.Allow("a") ? 1 : 0;
  EXPECT_EQ(allowed, 5);
}

TEST(RateLimiter, AFullTableDropsTheKeySeenLeastRecentlyNotEveryone) {
  FakeClock clock;
  RateLimiter r(1, 2, 3, clock.Fn());
  for (const char* k : {"a", "b", "c"}) {
    EXPECT_TRUE(r.Allow(k));
    EXPECT_TRUE(r.Allow(k));
    EXPECT_FALSE(r.Allow(k));  // each spent
  }
  EXPECT_FALSE(r.Allow("a"));  // "a" is now the most recent
  EXPECT_TRUE(r.Allow("d"));   // drops "b", the least recent
  EXPECT_EQ(r.keys(), 3u);
  EXPECT_FALSE(r.Allow("a"));  // still remembered: still limited
  EXPECT_FALSE(r.Allow("c"));
  EXPECT_TRUE(r.Allow("b"));  // forgotten, so fresh
}

TEST(RateLimiter, AFloodOfNewKeysKeepsTheTableBounded) {
  FakeClock clock;
  RateLimiter r(1, 1, 1000, clock.Fn());
  EXPECT_TRUE(r.Allow("participant"));
  for (int i = 0; i < 500; ++i) r.Allow("flood" + std::to_string(i));
  EXPECT_FALSE(r.Allow("participant"));  // 501 keys in a table of 1,000: nothing forgotten
  for (int i = 0; i < 100000; ++i) r.Allow("flood" + std::to_string(i));
  EXPECT_EQ(r.keys(), 1000u);
}

}  // namespace
}  // namespace facestudy::web
