// Shards and their merge on hand-made shard folders (no rendering): K/N parsed and
// bounded, each take in its share, the merged manifest in take order, and a shard that
// lacks a take of its share, a fractional shard number or a missing shard refused, and
// the Figure 5 picture of the whole set's item kept, another shard's left out.
#include "stimuli/stimulus_set/shards.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "stimuli/stimulus_set/stimulus_set.h"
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

TEST_F(ShardsTest, TheMergeKeepsTheFigureOfTheWholeSetsItem) {
  // Head speeds (mm/s): a 5, b 3, c 1. Shard 1 (a, c) drew c, shard 2 (b) drew b.
  const std::map<std::string, double> speed = {{"a", 5.0}, {"b", 3.0}, {"c", 1.0}};
  std::vector<fs::path> shards;
  for (int k : {1, 2}) {
    const fs::path d = Shard(k);
    formats::StimulusManifest m = formats::ReadStimulusManifest(d / kShardManifest);
    for (auto& e : m.expressions) {
      e.weights = {{"A", "weights/" + e.name + "_A.csv"}, {"B", "weights/" + e.name + "_B.csv"}};
      e.head_speed_mm_s = speed.at(e.name);
    }
    formats::WriteStimulusManifest(m, d / kShardManifest);
    EXPECT_EQ(Figure5Picture(m),
              fs::path("pictures") / (k == 1 ? "figure5_c.png" : "figure5_b.png"));
    std::ofstream(d / Figure5Picture(m)) << "figure of shard " << k;
    shards.push_back(d);
  }
  const MergeSummary s = MergeShards(shards, dir_ / "out");
  EXPECT_EQ(s.files, 8);  // 3 x 2 movies, the contact sheet once, c's figure
  std::ifstream in(dir_ / "out" / "pictures" / "figure5_c.png");
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "figure of shard 1");
  EXPECT_FALSE(fs::exists(dir_ / "out" / "pictures" / "figure5_b.png"));
}

TEST(Figure5PictureTest, IsNamedAfterTheTakeOfTheItemWhoseHeadMovesLeast) {
  formats::StimulusManifest m;
  EXPECT_EQ(Figure5Picture(m), fs::path());
  formats::ManifestExpression e;
  e.name = "Agreement Yes", e.take = "sub/agreement_yes.c3d", e.head_speed_mm_s = 2;
  e.movies = {{"A", "x_A.mp4"}, {"B", "x_B.mp4"}};
  m.expressions.push_back(e);
  EXPECT_EQ(Figure5Picture(m), fs::path()) << "no weights of A and B: nothing to draw";
  m.expressions[0].weights = {{"A", "weights/x_A.csv"}, {"B", "weights/x_B.csv"}};
  EXPECT_EQ(Figure5Picture(m), fs::path("pictures/figure5_agreement_yes.png"));
  e.name = "Happy", e.take = "happy.c3d", e.head_speed_mm_s = 1,
  e.weights = m.expressions[0].weights;
  m.expressions.push_back(e);
  EXPECT_EQ(Figure5Picture(m), fs::path("pictures/figure5_happy.png"));
  m.expressions[1].take.clear();  // a lab's own item: its name
  EXPECT_EQ(Figure5Picture(m), fs::path("pictures/figure5_happy.png"));
}

TEST_F(ShardsTest, AnIncompleteOrMalformedShardIsRefused) {
  EXPECT_NE(Error({Shard(1, "c.c3d"), Shard(2)}).find("lacks take 'c.c3d' of its share"),
            std::string::npos);
  EXPECT_NE(Error({Shard(1)}).find("shard 2 of 2 is missing"), std::string::npos);
  const fs::path s2 = Shard(2);
  std::ofstream(s2 / kShardFile)
      << R"({"format": "facestudy stimulus shard", "shard": 1.5, "of": 2, "takes": []})";
  EXPECT_NE(Error({Shard(1), s2}).find("shard.json: shard: is a number, not an integer"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
}  // namespace facestudy::stimulus_set
