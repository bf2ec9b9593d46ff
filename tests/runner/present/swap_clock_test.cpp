// The paced presenter's arithmetic of dropped refreshes and deadlines. The dropped-refresh
// rule is checked against the table of cases the page's droppedRefreshes passes too
// (tests/cases/dropped_refresh_cases.json, read by tests/web/page_logic_test.mjs).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "runner/present/swap_clock.h"

namespace facestudy {
namespace {

TEST(PacingTest, DropsFollowTheTableOfCases) {
  std::ifstream in(std::filesystem::path(FACESTUDY_SOURCE_DIR) / "tests" / "cases" /
                   "dropped_refresh_cases.json");
  const nlohmann::json cases = nlohmann::json::parse(in).at("cases");
  ASSERT_GE(cases.size(), 10u);
  for (const nlohmann::json& c : cases)
    EXPECT_EQ(present::DroppedByInterval(c.at("interval").get<double>(), c.at("period").get<double>()),
              c.at("dropped").get<int>())
        << c.at("what").get<std::string>();
}

// The paced presenter's rule, shared with bench/pacing_bench: a presenter a whole period
// behind restarts from now.
TEST(PacingTest, DeadlinesFollowThePeriod) {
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
