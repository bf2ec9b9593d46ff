// The model check as text (analysis/report/model_check_report.h): one line per statistic,
// NaN and infinity spelled as ReportNumber spells them everywhere ("undefined", "inf").
#include "analysis/report/model_check_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace facestudy::report {
namespace {

TEST(ModelCheckReportTest, TextSpellsNanAndInfinityAsEveryReportDoes) {
  ModelCheck c;
  const double inf = std::numeric_limits<double>::infinity();
  c.rows.push_back({"f", "anova F", 4.5, inf, 1.25, 2.5, inf, 20, true, true});
  c.rows.push_back({"r", "r", 0.5, std::nan(""), -0.25, 0.0, 0.75, 20, false, true});
  EXPECT_EQ(ModelCheckText(c),
            "statistic     paper      ours    median  simulated 95 % range    paper inside\n"
            "anova F         4.5       inf       2.5  [1.25, inf]             yes\n"
            "r               0.5  undefined         0  [-0.25, 0.75]           NO\n"
            "1 of 2 of the paper's values lie inside the simulated 95 % ranges.\n");
}

}  // namespace
}  // namespace facestudy::report
