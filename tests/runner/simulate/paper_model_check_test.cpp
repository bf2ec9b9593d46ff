// The observer model checked against the paper (runner/simulate/paper_model_check.h):
// every statistic once, in order, with the paper's value, this study's (seed `our_seed`)
// and the ranges of the simulated studies; the sentence that says what was simulated.
#include "runner/simulate/paper_model_check.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/runner/temp_dir.h"

namespace facestudy::simulate {
namespace {

class PaperModelCheckTest : public test::TempDir {
 protected:
  void SetUp() override {
    TempDir::SetUp();
    p_.pairs = test::WriteItemsManifest(dir_, 6, test::ItemMetrics::kAll);
    p_.stimuli = dir_;
    p_.blocks = 4, p_.seed = 2006, p_.name = "check";
    p_.condition_pairs = {{"A", "B"}};
  }
  protocol::Protocol p_;
};

bool SameOrBothNan(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

TEST_F(PaperModelCheckTest, RowsAreThePaperBesideTheSimulatedStudies) {
  const PaperStudySimulator sim(p_, 8);
  ObserverModel model;
  model.intercept = 0;  // no preference: few expressions significant
  const report::ModelCheck c = PaperModelCheck(sim, model, 20, 3, "A test model.");
  EXPECT_EQ(c.model,
            "A test model. 20 simulated studies of 8 participants and 6 expressions (seeds 1 to "
            "20); this study is seed 3.");
  EXPECT_EQ(c.compared, "Curio et al. 2006, 19 real observers");
  ASSERT_EQ(c.rows.size(), static_cast<size_t>(kPaperStatisticCount));
  const StudyMoments ours = sim.Study(model, 3);
  const std::vector<MomentRange> ranges = SimulatedRanges(sim, model, 20);
  for (size_t k = 0; k < c.rows.size(); ++k) {
    const PaperStatistic& st = PaperStatistics()[k];
    EXPECT_EQ(c.rows[k].key, st.key);
    EXPECT_EQ(c.rows[k].paper, st.paper);
    EXPECT_EQ(c.rows[k].fitted, st.fitted);
    EXPECT_TRUE(SameOrBothNan(c.rows[k].ours, ours[k])) << st.key;
    EXPECT_TRUE(SameOrBothNan(c.rows[k].low, ranges[k].low)) << st.key;
    EXPECT_TRUE(SameOrBothNan(c.rows[k].high, ranges[k].high)) << st.key;
    EXPECT_EQ(c.rows[k].inside, ranges[k].inside) << st.key;
  }
  // A stronger preference for A: more expressions significant in this study.
  model.intercept = 2.0;
  EXPECT_GT(PaperModelCheck(sim, model, 20, 3, "").rows[kSignificantExpressions].ours,
            c.rows[kSignificantExpressions].ours);
}

}  // namespace
}  // namespace facestudy::simulate
