// What `facestudy stimuli` prints of a stimulus set's summary (StimulusSetSummary::
// WrittenReport): the manifest written for a whole set, the share for a shard, each
// followed by BriefReport().

#include "stimuli/stimulus_set/stimulus_set.h"

#include <gtest/gtest.h>

namespace facestudy::stimulus_set {
namespace {

StimulusSetSummary Summary() {
  StimulusSetSummary s;
  s.expressions = 3, s.movies = 6, s.frames = 270;
  s.out = "results/set";
  s.renderer = "llvmpipe";
  return s;
}

TEST(WrittenReport, NamesTheManifestOfAWholeSet) {
  const StimulusSetSummary s = Summary();
  EXPECT_EQ(s.WrittenReport(), "wrote results/set/manifest.json\n" + s.BriefReport());
  EXPECT_EQ(s.BriefReport().substr(0, 38), "3 expressions, 6 movies, 270 frames in");
}

TEST(WrittenReport, NamesTheShareOfAShard) {
  StimulusSetSummary s = Summary();
  s.shard = {2, 5};
  s.expressions = 1;
  EXPECT_EQ(s.WrittenReport(),
            "wrote shard 2 of 5 (1 of the takes) to results/set\n" + s.BriefReport());
}

}  // namespace
}  // namespace facestudy::stimulus_set
