// Power by simulation, by property: the type-I error rate without an effect, power near 1
// with a large one, rising with the sample size, and the same seed giving the same figures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "runner/simulate/power.h"
#include "tests/runner/temp_dir.h"

namespace facestudy::simulate {
namespace {

namespace fs = std::filesystem;

class PowerTest : public test::TempDir {
 protected:
  void SetUp() override {
    TempDir::SetUp();
    p_.pairs = test::WriteItemsManifest(dir_, 4, test::ItemMetrics::kHeadSpeed);
    p_.stimuli = dir_;
    p_.blocks = 6;
  }
  protocol::Protocol p_;
};

TEST_F(PowerTest, NoEffectGivesAlphaAndALargeEffectGivesPowerNearOne) {
  PowerOptions o;
  o.participants = {20};
  o.simulations = 1000;
  o.model.intercept = 0, o.model.speed_slope = 0, o.model.movies_slope = 0;
  const PowerPoint null_pt = EstimatePower(p_, o)[0];
  for (double power : null_pt.expression_power) {
    EXPECT_GT(power, 0.02);  // 0.05 nominal; binomial sd over 1000 studies is 0.007
    EXPECT_LT(power, 0.09);
  }
  EXPECT_LT(null_pt.anova_power, 0.09);
  o.model.intercept = 1.5;
  const PowerPoint big = EstimatePower(p_, o)[0];
  for (double power : big.expression_power) EXPECT_GT(power, 0.95);
  EXPECT_GE(big.any_expression_power, big.expression_power[0]);
}

TEST_F(PowerTest, PowerRisesWithParticipantsAndIsReproducible) {
  PowerOptions o;
  o.participants = {6, 20, 60};
  o.simulations = 400;
  o.model.intercept = 0.3, o.model.speed_slope = 0;
  const auto a = EstimatePower(p_, o), b = EstimatePower(p_, o);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_LT(a[0].expression_power[0], a[1].expression_power[0]);
  EXPECT_LT(a[1].expression_power[0], a[2].expression_power[0]);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].expression_power, b[i].expression_power);
}

}  // namespace
}  // namespace facestudy::simulate
