// The session's one line for the experimenter (`facestudy run`).
#include "runner/present/presenter.h"

#include <gtest/gtest.h>

namespace facestudy::present {
namespace {

SessionSummary ASummary() {
  SessionSummary s;
  s.participant = "P07";
  s.trials = 24, s.dropped_refreshes = 3, s.repeated_trials = 1;
  s.timing_mode = "paced", s.driver = "llvmpipe", s.timestamp_source = "steady clock";
  s.scheduling = "SCHED_FIFO 10", s.back_buffer = "kept";
  s.measured_refresh_hz = 59.951;
  s.max_work_ms = 4.567;
  s.work_ms_medians = {3.0, 1.0, 2.5, 9.0};  // sorted 1, 2.5, 3, 9: the upper middle, 3
  return s;
}

TEST(SessionSummary, BriefReportNamesEveryFigure) {
  EXPECT_EQ(ASummary().BriefReport(),
            "P07: 24 trials recorded, 3 dropped refreshes, 1 trials repeated, timing paced "
            "(measured 60.0 Hz, steady clock, SCHED_FIFO 10, back buffer kept), work per "
            "refresh: median 3.00 ms, max 4.57 ms, llvmpipe");
}

TEST(SessionSummary, BriefReportOfAQuitSessionWithNoTrial) {
  SessionSummary s = ASummary();
  s.work_ms_medians.clear();
  s.quit_early = true;
  const std::string r = s.BriefReport();
  EXPECT_NE(r.find("median 0.00 ms, max 4.57 ms"), std::string::npos) << r;
  const std::string end = "ms, llvmpipe, quit early (recorded trials kept)";
  ASSERT_GT(r.size(), end.size());
  EXPECT_EQ(r.substr(r.size() - end.size()), end);
}

}  // namespace
}  // namespace facestudy::present
