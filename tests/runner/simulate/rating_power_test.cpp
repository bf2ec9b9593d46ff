// The power of rating designs (runner/simulate/rating_power.h, `facestudy power` on an acr
// or mushra protocol): no difference is found about as often as alpha says, a large one
// more often with more raters, the table's columns name each condition against the base,
// and a pilot of choices is refused for a rating design.
#include "runner/simulate/rating_power.h"

#include <gtest/gtest.h>

#include <string>

#include "facestudy/common/input_error.h"
#include "runner/simulate/power_study.h"
#include "tests/runner/temp_dir.h"

namespace facestudy::simulate {
namespace {

class RatingPowerTest : public test::TempDir {
 protected:
  protocol::Protocol Resolved(const std::string& design) {
    protocol::Protocol p = protocol::ReadProtocol(Write(
        "p.toml",
        "[study]\nname = \"r\"\nstimuli = \"set\"\nblocks = 1\nseed = 5\n\n[design]\n" + design));
    protocol::ResolvePairs(p);
    return p;
  }
};

TEST_F(RatingPowerTest, NoDifferenceIsFoundAtAboutAlphaAndALargeOneMoreOftenWithMoreRaters) {
  test::WriteStandInSet(dir_ / "set", {"base", "ours"}, 4);
  const protocol::Protocol p = Resolved("kind = \"acr\"\n");
  PowerOptions o;
  o.participants = {4, 16};
  o.simulations = 60;
  o.seed = 9;
  const RatingPower none = EstimateRatingPower(p, o);
  ASSERT_EQ(none.conditions, (std::vector<std::string>{"base", "ours"}));
  ASSERT_EQ(none.points.size(), 2u);
  for (const RatingPowerPoint& pt : none.points) {
    std::printf("no difference, %d raters: %.3f significant\n", pt.participants, pt.power[0]);
    EXPECT_LE(pt.power[0], 0.2);  // alpha 0.05 over 60 studies: 3 expected
  }
  o.model.rater.quality["ours"] = 0.62;
  const RatingPower some = EstimateRatingPower(p, o);
  std::printf("ours 0.62 against 0.5: %.3f at 4 raters, %.3f at 16\n", some.points[0].power[0],
              some.points[1].power[0]);
  EXPECT_GT(some.points[1].power[0], some.points[0].power[0] + 0.2);
  EXPECT_GT(some.points[1].power[0], 0.8);
  EXPECT_EQ(some.points[1].all_power, some.points[1].power[0]);  // one test: the same
}

TEST_F(RatingPowerTest, AMushraStudyTestsEachClipAgainstTheHiddenReferenceOnItsSlider) {
  test::WriteStandInSet(dir_ / "set", {"ref", "ours"}, 3);
  const protocol::Protocol p = Resolved("kind = \"mushra\"\nreference = \"ref\"\n");
  PowerOptions o;
  o.participants = {6};
  o.simulations = 10;
  const PowerStudySummary s = PowerStudy(p, o);
  EXPECT_EQ(s.model, PowerModel::kRater);
  EXPECT_EQ(s.base, "ref");
  EXPECT_EQ(s.table.columns, (std::vector<std::string>{"all_conditions", "ours_vs_ref",
                                                       "anchor_quarter_resolution_vs_ref"}));
  // 0.5 and 0.2 against 0.95 on a 0-100 slider: found in every study.
  EXPECT_EQ(s.table.power[0][1], 1.0);
  EXPECT_EQ(s.table.power[0][2], 1.0);
  const std::string text = s.BriefReport();
  EXPECT_NE(text.find("per condition against ref (ours, anchor_quarter_resolution)"),
            std::string::npos)
      << text;
}

TEST_F(RatingPowerTest, APilotOfChoicesIsRefusedForARatingDesign) {
  test::WriteStandInSet(dir_ / "set", {"base", "ours"}, 2);
  const protocol::Protocol p = Resolved("kind = \"acr\"\n");
  PowerOptions o;
  o.participants = {4};
  o.simulations = 2;
  const std::vector<formats::Trial> pilot(1);
  try {
    PowerStudy(p, o, &pilot, "pilot.csv");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pilot.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rates them"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace facestudy::simulate
