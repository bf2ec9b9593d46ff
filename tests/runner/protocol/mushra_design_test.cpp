// A MUSHRA design ([design] kind = "mushra"): one trial an item, the labelled reference and
// hidden every rated condition, the reference and the anchors, whose paths ResolvePairs
// names (AnchorMoviePath) before they exist; a slider question by default; a set condition
// that takes an anchor's name refused.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "facestudy/common/input_error.h"
#include "runner/protocol/protocol.h"
#include "runner/schedule/design_summary.h"
#include "runner/session/session.h"
#include "tests/runner/temp_dir.h"

namespace facestudy {
namespace {

using MushraFile = test::TempDir;
using Hidden = std::vector<std::pair<std::string, std::string>>;

std::string MushraProtocol(const std::string& keys) {
  return "[study]\nname = \"m\"\nstimuli = \"set\"\nblocks = 2\nseed = 5\n\n[design]\nkind = "
         "\"mushra\"\nreference = \"ref\"\n" +
         keys;
}

TEST_F(MushraFile, EachItemIsOneTrialOfEveryConditionTheHiddenReferenceAndTheAnchors) {
  test::WriteStandInSet(dir_ / "set", {"ref", "ours", "base"}, 3);
  protocol::Protocol p = protocol::ReadProtocol(
      Write("p.toml", MushraProtocol("anchors = [\"quarter_resolution\", \"frame_drop\"]\n")));
  EXPECT_TRUE(p.design.mushra() && p.design.ratings());
  ASSERT_EQ(p.design.questions.size(), 1u);
  EXPECT_EQ(p.design.questions[0].scale.kind, "slider");
  EXPECT_EQ(p.design.questions[0].scale.max, 100);
  protocol::ResolvePairs(p);
  ASSERT_EQ(p.pairs.size(), 3u);
  const protocol::Pair& i2 = p.pairs[1];
  EXPECT_EQ(i2.movie_a, "I2_ref.mp4");
  EXPECT_EQ(i2.hidden,
            (Hidden{{"ours", "I2_ours.mp4"},
                    {"base", "I2_base.mp4"},
                    {"ref", "I2_ref.mp4"},
                    {"anchor_quarter_resolution", "anchors/I2_ref_quarter_resolution.mp4"},
                    {"anchor_frame_drop", "anchors/I2_ref_frame_drop.mp4"}}));
  EXPECT_EQ(session::SessionRules::Of(p).clips_rated, 5);
  p.repeat_dropped_trials = true;  // late refreshes never repeat a MUSHRA trial
  EXPECT_FALSE(session::RepeatPolicy::Of(p).dropped_refreshes);
  const std::string plan = schedule::SummarizeDesign(p).Report();  // facestudy plan's words
  for (const char* said : {"kind: mushra (the labelled reference and the hidden clips at once",
                           "hidden clips: ours, base, ref, anchor_quarter_resolution, "
                           "anchor_frame_drop",
                           "questions: quality (a slider from 0 to 100)", "trials per block: 3"})
    EXPECT_NE(plan.find(said), std::string::npos) << said << "\n" << plan;
  EXPECT_EQ(plan.find("side by side"), std::string::npos) << plan;
}

TEST_F(MushraFile, TheRatedConditionsMayBeListedAndTheAnchorIsQuarterResolutionByDefault) {
  test::WriteStandInSet(dir_ / "set", {"ref", "ours", "base"}, 1);
  protocol::Protocol p =
      protocol::ReadProtocol(Write("p.toml", MushraProtocol("conditions = [\"base\"]\n")));
  protocol::ResolvePairs(p);
  ASSERT_EQ(p.pairs.size(), 1u);
  EXPECT_EQ(p.pairs[0].hidden,
            (Hidden{{"base", "I1_base.mp4"},
                    {"ref", "I1_ref.mp4"},
                    {"anchor_quarter_resolution", "anchors/I1_ref_quarter_resolution.mp4"}}));
}

TEST_F(MushraFile, ASetConditionNamedAsAnAnchorIsRefused) {
  test::WriteStandInSet(dir_ / "set", {"ref", "anchor_quarter_resolution"}, 1);
  protocol::Protocol p = protocol::ReadProtocol(Write("p.toml", MushraProtocol("")));
  try {
    protocol::ResolvePairs(p);
    FAIL() << "a condition named as the anchor was taken";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("the set has a condition named 'anchor_quarter_resolution'"),
        std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace facestudy
