// The demo as a library call: its options refused before anything is written, and the
// closing text the command prints, line by line.
#include "runner/demo/demo.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "facestudy/common/input_error.h"
#include "tests/temp_dir.h"

namespace facestudy::demo {
namespace {
namespace fs = std::filesystem;

class DemoTest : public test::TempDir {};

TEST_F(DemoTest, ParticipantsOutside2To1000AreRefusedBeforeAnythingIsWritten) {
  for (const int n : {-1, 0, 1, 1001}) {
    DemoOptions o;
    o.out = dir_ / "demo";
    o.participants = n;
    std::vector<DemoStep> steps;
    try {
      RunDemo(o, [&](const DemoStep& s) { steps.push_back(s); });
      ADD_FAILURE() << n << " participants accepted";
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "`participants`: must be 2 to 1000");
    }
    EXPECT_TRUE(steps.empty()) << n;
    EXPECT_TRUE(fs::is_empty(dir_)) << n;  // no folder, no staging folder
  }
}

TEST(DemoSummary, BriefReportIsTheTablesBetweenTheirTitlesAndTheReportsPath) {
  DemoSummary s;
  s.out = "results/x";
  s.paper_table = "PAPER\n";
  s.model_check = "CHECK\n";
  EXPECT_EQ(s.BriefReport(),
            "\nThe participants are SIMULATED (observer model of runner/simulate/observer.h); "
            "the paper's\nvalues come from 19 real observers.\n\nPAPER\n\nThe observer model "
            "beside the paper: 200 simulated studies of this design (docs/observer.md)\n\n"
            "CHECK\n\nreport: results/x/report.html\n");
}

}  // namespace
}  // namespace facestudy::demo
