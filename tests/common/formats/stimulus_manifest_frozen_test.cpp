// The manifest's frozen movies (catch trials' still clips): `frozen` {condition: path} and
// their digests under "frozen:<condition>" read back as written, are written only where
// an item has one, and a frozen movie or digest of nothing the item has is refused with
// its key path.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "tests/temp_dir.h"

namespace facestudy::formats {
namespace {

class ManifestFrozenTest : public test::TempDir {
 protected:
  std::string Read(const std::string& name) {
    std::ifstream in(dir_ / name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  std::string ErrorOf(const std::string& text) {
    Write("m.json", text);
    try {
      ReadStimulusManifest(dir_ / "m.json");
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError for " << text;
    return "";
  }
  static StimulusManifest TwoItems() {
    StimulusManifest m;
    m.conditions = {"ours", "base"};
    for (const char* name : {"happy", "sad"}) {
      ManifestExpression e;
      e.name = name;
      e.movies = {{"ours", std::string(name) + "_ours.mp4"},
                  {"base", std::string(name) + "_base.mp4"}};
      e.sha256 = {{"ours", std::string(64, '1')}, {"base", std::string(64, '2')}};
      m.expressions.push_back(e);
    }
    return m;
  }
};

TEST_F(ManifestFrozenTest, FrozenMoviesAndTheirDigestsRoundTrip) {
  EXPECT_EQ(FrozenDigestKey("ours"), "frozen:ours");
  StimulusManifest m = TwoItems();
  m.expressions[0].frozen["ours"] = "catch/happy_ours_frozen.mp4";
  m.expressions[0].sha256[FrozenDigestKey("ours")] = std::string(64, 'f');
  WriteStimulusManifest(m, dir_ / "manifest.json");
  const StimulusManifest r = ReadStimulusManifest(dir_ / "manifest.json");
  EXPECT_EQ(r.expressions[0].frozen,
            (std::map<std::string, std::string>{{"ours", "catch/happy_ours_frozen.mp4"}}));
  EXPECT_EQ(r.expressions[0].sha256.at("frozen:ours"), std::string(64, 'f'));
  EXPECT_EQ(r.expressions[0].sha256.at("ours"), std::string(64, '1'));  // kept beside it
  EXPECT_TRUE(r.expressions[1].frozen.empty());
  // Written only for the item that has one: "frozen" appears once in the file.
  const std::string bytes = Read("manifest.json");
  const size_t first = bytes.find("\"frozen\"");
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(bytes.find("\"frozen\"", first + 1), std::string::npos);
  WriteStimulusManifest(r, dir_ / "manifest.json");
  EXPECT_EQ(Read("manifest.json"), bytes);
}

TEST_F(ManifestFrozenTest, AFrozenMovieOrDigestOfNothingTheItemHasIsRefused) {
  const std::string head =
      R"({"schema": 2, "conditions": ["ours", "base"], "expressions": [{"name": "happy", )"
      R"("movies": {"ours": "o.mp4", "base": "b.mp4"}, )";
  std::string e = ErrorOf(head + R"("frozen": {"lowres": "catch/x.mp4"}}]})");
  EXPECT_NE(e.find("expressions[0].frozen.lowres: is a frozen movie of a condition the set does "
                   "not list"),
            std::string::npos)
      << e;
  // A digest of a frozen movie the item does not record.
  e = ErrorOf(head + R"("sha256": {"frozen:base": ")" + std::string(64, 'a') + R"("}}]})");
  EXPECT_NE(e.find("expressions[0].sha256.frozen:base: is the digest of no movie of the item"),
            std::string::npos)
      << e;
  e = ErrorOf(head + R"("frozen": {"ours": "../../etc/x.mp4"}}]})");
  EXPECT_NE(e.find("'../../etc/x.mp4' leads out of"), std::string::npos) << e;
  e = ErrorOf(head + R"("frozen": {"ours": ""}}]})");
  EXPECT_NE(e.find("expressions[0].frozen.ours: names an empty movie"), std::string::npos) << e;
  // Its digest with the frozen movie it belongs to is read.
  Write("ok.json", head + R"("frozen": {"base": "catch/b.mp4"}, "sha256": {"frozen:base": ")" +
                       std::string(64, 'c') + R"("}}]})");
  EXPECT_EQ(ReadStimulusManifest(dir_ / "ok.json").expressions[0].sha256.at("frozen:base"),
            std::string(64, 'c'));
}

}  // namespace
}  // namespace facestudy::formats
