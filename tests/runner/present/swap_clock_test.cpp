// The paced presenter's arithmetic of dropped refreshes and deadlines.
#include <gtest/gtest.h>

#include <chrono>

#include "runner/present/swap_clock.h"

namespace facestudy {
namespace {

// The paced presenter's rules, shared with bench/pacing_bench: an interval counts as
// dropped refreshes beyond 1.5 periods; a presenter a whole period behind restarts from now.
TEST(PacingTest, DropsAndDeadlinesFollowThePeriod) {
  const double period = 1.0 / 90;
  EXPECT_EQ(present::DroppedByInterval(period, period), 0);
  EXPECT_EQ(present::DroppedByInterval(1.49 * period, period), 0);
  EXPECT_EQ(present::DroppedByInterval(1.51 * period, period), 1);
  EXPECT_EQ(present::DroppedByInterval(3.2 * period, period), 2);
  using std::chrono::milliseconds;
  const std::chrono::steady_clock::time_point t0{};
  EXPECT_EQ(present::NextPacedDeadline(t0, milliseconds(10), t0 + milliseconds(5)),
            t0 + milliseconds(10));
  EXPECT_EQ(present::NextPacedDeadline(t0, milliseconds(10), t0 + milliseconds(19)),
            t0 + milliseconds(10));  // late, but less than a period behind: catches up
  EXPECT_EQ(present::NextPacedDeadline(t0, milliseconds(10), t0 + milliseconds(25)),
            t0 + milliseconds(25));
}

}  // namespace
}  // namespace facestudy
