// The movies a protocol's catch trials need: a protocol read from its TOML with a [catch]
// table of kind "frozen" gets each item's first-condition clip frozen at the path its
// catch pair names, recorded in the set's manifest, so that the session's movie check then
// passes; a second call makes nothing; an XAB protocol's "identical" catch trials and a
// protocol without [catch] make nothing and say why.
#include "runner/catch_movies/catch_movies.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "facestudy/formats/stimulus_manifest.h"
#include "media/h264_writer.h"
#include "media/probe.h"
#include "runner/session/movie_check.h"
#include "tests/temp_dir.h"

namespace facestudy::catch_movies {
namespace {
namespace fs = std::filesystem;

class CatchMoviesTest : public test::TempDir {
 protected:
  void SetUp() override {
    TempDir::SetUp();
    formats::StimulusManifest m;
    m.conditions = {"ours", "base"};
    m.fps = 30, m.width = 64, m.height = 48;
    for (const std::string item : {"happy", "sad one"}) {
      formats::ManifestExpression e;
      e.name = item;
      for (const std::string c : {"ours", "base"}) {
        e.movies[c] = "movies/" + c + "/" + item + ".mp4";
        Movie(e.movies[c]);
      }
      e.reference = "movies/reference/" + item + ".mp4";
      Movie(e.reference);
      m.expressions.push_back(e);
    }
    formats::WriteStimulusManifest(m, dir_ / "set" / "manifest.json");
  }
  // A 5-frame 64 x 48 movie at 30 fps, brightening a frame.
  void Movie(const std::string& rel) {
    fs::create_directories((dir_ / "set" / rel).parent_path());
    video::H264Mp4Writer w(dir_ / "set" / rel, {64, 48, 30, 20, "ultrafast", 1});
    for (int f = 0; f < 5; ++f)
      w.Add(std::vector<uint8_t>(64 * 48 * 3, static_cast<uint8_t>(60 + 30 * f)));
    w.Finish();
  }
  // A protocol of design `kind` over the set, with `catch_table` after it.
  CatchMoviesOptions Protocol(const std::string& kind, const std::string& catch_table) {
    const fs::path file = Write("p.toml",
                                "[study]\nname = \"c\"\nstimuli = \"set\"\nblocks = 2\n"
                                "seed = 5\n\n[design]\nkind = \"" +
                                    kind + "\"\n\n" + catch_table);
    CatchMoviesOptions o;
    o.protocol = file, o.quiet = true;
    return o;
  }
};

TEST_F(CatchMoviesTest, AFrozenCatchTableGetsItsMoviesAndTheMovieCheckPasses) {
  const CatchMoviesOptions o = Protocol("pairs", "[catch]\nper_block = 1\nkind = \"frozen\"\n");
  const CatchMoviesSummary s = MakeCatchMovies(o);
  EXPECT_EQ(s.kind, "frozen");
  EXPECT_EQ(s.movies.made, 2);
  EXPECT_EQ(s.movies.present, 0);
  // The paths the catch pairs name: the design's first condition, names kept to safe bytes.
  EXPECT_EQ(s.movies.written, (std::vector<std::string>{"catch/happy_ours_frozen.mp4",
                                                        "catch/sad_one_ours_frozen.mp4"}));
  ASSERT_EQ(s.Notes().size(), 1u);
  EXPECT_NE(s.Notes()[0].find("made 2 frozen catch movies in "), std::string::npos) << s.Notes()[0];
  EXPECT_NE(s.BriefReport().find("frozen catch movies: 2 made (catch/happy_ours_frozen.mp4, "
                                 "catch/sad_one_ours_frozen.mp4), 0 already there, in "),
            std::string::npos)
      << s.BriefReport();
  EXPECT_EQ(video::ProbeMovie(dir_ / "set/catch/sad_one_ours_frozen.mp4").frames, 5);
  const formats::StimulusManifest m = formats::ReadStimulusManifest(dir_ / "set/manifest.json");
  EXPECT_EQ(m.Find("sad one")->frozen.at("ours"), "catch/sad_one_ours_frozen.mp4");
  EXPECT_EQ(m.Find("sad one")->sha256.count("frozen:ours"), 1u);
  // The session's movie check (the window's and the page's) now finds every clip.
  protocol::Protocol p = protocol::ReadProtocol(o.protocol);
  protocol::ResolvePairs(p);
  ASSERT_EQ(FrozenMoviesOf(p).size(), 2u);
  EXPECT_EQ(FrozenMoviesOf(p)[0].source, "movies/ours/happy.mp4");
  EXPECT_EQ(FrozenMoviesOf(p)[0].condition, "ours");
  const session::CheckedMovies checked = session::CheckMovies(p, session::Viewer::kBrowser);
  EXPECT_EQ(checked.movies.at("catch/happy_ours_frozen.mp4").frames, 5);
  // A second call: nothing made, nothing to say.
  const CatchMoviesSummary again = MakeCatchMovies(p, true);
  EXPECT_EQ(again.movies.made, 0);
  EXPECT_EQ(again.movies.present, 2);
  EXPECT_TRUE(again.Notes().empty());
}

TEST_F(CatchMoviesTest, IdenticalCatchTrialsAndNoCatchTrialsMakeNothing) {
  const CatchMoviesSummary xab = MakeCatchMovies(Protocol("xab", "[catch]\nper_block = 1\n"));
  EXPECT_EQ(xab.kind, "identical");
  EXPECT_EQ(xab.movies.made, 0);
  EXPECT_TRUE(xab.Notes().empty());
  EXPECT_EQ(xab.BriefReport(),
            "its catch trials (kind \"identical\") show the stimulus set's own clips: no movies "
            "to make");
  const CatchMoviesSummary none = MakeCatchMovies(Protocol("pairs", ""));
  EXPECT_EQ(none.kind, "");
  EXPECT_EQ(none.BriefReport(), "the protocol has no catch trials: no movies to make");
  EXPECT_FALSE(fs::exists(dir_ / "set/catch"));
  EXPECT_TRUE(
      formats::ReadStimulusManifest(dir_ / "set/manifest.json").expressions[0].frozen.empty());
}

}  // namespace
}  // namespace facestudy::catch_movies
