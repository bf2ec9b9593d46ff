// Shards and their merge on hand-made shard folders (no rendering): K/N parsed and
// bounded, each take in its share, the merged manifest in take order, and a shard that
// lacks a take of its share, a fractional shard number or a missing shard refused.
#include "stimuli/stimulus_set/shards.h"

#include <gtest/gtest.h>

#include <fstream>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "tests/temp_dir.h"

namespace facestudy::stimulus_set {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTakes = {"a.c3d", "b.c3d", "c.c3d"};

class ShardsTest : public test::TempDir {
 protected:
  // Shard k of 2 with its takes' manifest entries (all of its share unless `skip`).
  fs::path Shard(int k, const std::string& skip = "") {
    const fs::path d = dir_ / ("s" + std::to_string(k));
    fs::create_directories(d / "pictures");
    std::ofstream(d / "pictures" / "contact_sheet.png") << "sheet";
    formats::StimulusManifest m;
    m.renderer = "test", m.eyes = "none";
    for (size_t t = 0; t < kTakes.size(); ++t) {
      if (!InShard({k, 2}, t) || kTakes[t] == skip) continue;
      formats::ManifestExpression e;
      e.name = kTakes[t].substr(0, 1), e.take = kTakes[t];
      e.movies = {{"A", e.name + "_A.mp4"}, {"B", e.name + "_B.mp4"}};
      for (const char* c : {"_A.mp4", "_B.mp4"}) std::ofstream(d / (e.name + c)) << e.name;
      m.expressions.push_back(e);
    }
    formats::WriteStimulusManifest(m, d / kShardManifest);
    WriteShardFile(d, {k, 2}, kTakes);
    return d;
  }
  std::string Error(const std::vector<fs::path>& shards) {
    try {
      MergeShards(shards, dir_ / "out");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ShardsTest, ParseAndShare) {
  EXPECT_EQ(ParseShard("2/3").index, 2);
  EXPECT_EQ(ParseShard("2/3").count, 3);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "1/20000", "1/3x"})
    EXPECT_THROW(ParseShard(bad), InputError) << bad;
  EXPECT_TRUE(InShard({1, 2}, 0));
  EXPECT_FALSE(InShard({1, 2}, 1));
  EXPECT_TRUE(InShard({2, 2}, 1));
  EXPECT_TRUE(InShard({1, 2}, 2));
}

TEST_F(ShardsTest, MergedInTakeOrder) {
  const MergeSummary s = MergeShards({Shard(2), Shard(1)}, dir_ / "out");
  EXPECT_EQ(s.shards, 2);
  EXPECT_EQ(s.expressions, 3);
  const formats::StimulusManifest m = formats::ReadStimulusManifest(dir_ / "out" / "manifest.json");
  ASSERT_EQ(m.expressions.size(), 3u);
  EXPECT_EQ(m.expressions[0].take, "a.c3d");
  EXPECT_EQ(m.expressions[1].take, "b.c3d");
  EXPECT_EQ(m.expressions[2].take, "c.c3d");
  EXPECT_EQ(m.eyes, "none");
  EXPECT_TRUE(fs::exists(dir_ / "out" / "pictures" / "contact_sheet.png"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / kShardFile));
}

TEST_F(ShardsTest, AnIncompleteOrMalformedShardIsRefused) {
  EXPECT_NE(Error({Shard(1, "c.c3d"), Shard(2)}).find("lacks take 'c.c3d' of its share"),
            std::string::npos);
  EXPECT_NE(Error({Shard(1)}).find("shard 2 of 2 is missing"), std::string::npos);
  const fs::path s2 = Shard(2);
  std::ofstream(s2 / kShardFile)
      << R"({"format": "facestudy stimulus shard", "shard": 1.5, "of": 2, "takes": []})";
  EXPECT_NE(Error({Shard(1), s2}).find("must be whole numbers"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
}  // namespace facestudy::stimulus_set
