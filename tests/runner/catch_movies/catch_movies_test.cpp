// The movies a protocol's catch trials need: a protocol read from its TOML with a [catch]
// table of kind "frozen" gets each item's first-condition clip frozen at the path its
// catch pair names, recorded in the set's manifest, so that the session's movie check then
// passes; a second call makes nothing; an XAB protocol's "identical" catch trials and a
// protocol without [catch] make nothing and say why.
#include "runner/catch_movies/catch_movies.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "media/audio_track.h"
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
  // A 30-frame 64 x 48 movie at 30 fps, 4 levels brighter a frame, with a 1 s 440 Hz tone.
  void SoundMovie(const std::string& rel) {
    audio::Audio tone;
    tone.rate_hz = 48000;
    tone.channels.assign(1, std::vector<float>(48000));
    for (size_t i = 0; i < tone.channels[0].size(); ++i)
      tone.channels[0][i] = static_cast<float>(0.2 * std::sin(2 * M_PI * 440 * i / 48000.0));
    video::H264Options o{64, 48, 30, 20, "ultrafast", 1};
    o.audio = std::make_shared<const audio::Audio>(std::move(tone));
    fs::create_directories((dir_ / "set" / rel).parent_path());
    video::H264Mp4Writer w(dir_ / "set" / rel, o);
    for (int f = 0; f < 30; ++f)
      w.Add(std::vector<uint8_t>(64 * 48 * 3, static_cast<uint8_t>(40 + 4 * f)));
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

// A pairs protocol with sound and [catch] kind = "offset": each item's first-condition
// clip is copied with its pictures 400 ms (12 frames at 30 fps) behind its sound, which it
// keeps from frame 0; the copy has the source's 30 frames, its first 13 the source's frame
// 0 and frame 13 the source's frame 1; the movie check passes. Without sound in the
// protocol the kind is refused at the [catch] line, and a clip without sound at the clip.
TEST_F(CatchMoviesTest, AnOffsetCatchTableGetsCopiesOutOfSyncWithTheirSound) {
  for (const std::string item : {"happy", "sad one"}) SoundMovie("movies/ours/" + item + ".mp4");
  const std::string audio = "[audio]\nplay = \"left\"\nrequired = false\n\n";
  const CatchMoviesOptions o =
      Protocol("pairs", audio + "[catch]\nper_block = 1\nkind = \"offset\"\n");
  const CatchMoviesSummary s = MakeCatchMovies(o);
  EXPECT_EQ(s.kind, "offset");
  EXPECT_EQ(s.movies.made, 2);
  EXPECT_EQ(s.movies.written, (std::vector<std::string>{"catch/happy_ours_offset400.mp4",
                                                        "catch/sad_one_ours_offset400.mp4"}));
  ASSERT_EQ(s.Notes().size(), 1u);
  EXPECT_NE(s.Notes()[0].find("made 2 offset catch movies in "), std::string::npos) << s.Notes()[0];
  const fs::path copy = dir_ / "set/catch/happy_ours_offset400.mp4";
  std::vector<std::vector<uint8_t>> frames;
  const video::MovieInfo info = video::ProbeMovie(copy, &frames);
  ASSERT_EQ(info.frames, 30);
  auto mean = [&](int f) {
    double sum = 0;
    for (uint8_t b : frames[static_cast<size_t>(f)]) sum += b;
    return sum / static_cast<double>(frames[static_cast<size_t>(f)].size());
  };
  EXPECT_NEAR(mean(12), mean(0), 1.0);        // frame 0 held for the lag
  EXPECT_NEAR(mean(13) - mean(0), 4.0, 1.5);  // then the source's frame 1 (4 levels up)
  const std::optional<video::AudioStreamInfo> a = video::ProbeAudio(copy);
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->start_s, 0.0, 1e-3);
  EXPECT_NEAR(a->duration_s, 1.0, 0.03);
  const formats::StimulusManifest m = formats::ReadStimulusManifest(dir_ / "set/manifest.json");
  EXPECT_EQ(m.Find("happy")->offset.at("ours"), "catch/happy_ours_offset400.mp4");
  EXPECT_EQ(m.Find("happy")->sha256.count("offset:ours"), 1u);
  EXPECT_TRUE(m.Find("happy")->frozen.empty());
  protocol::Protocol p = protocol::ReadProtocol(o.protocol);
  protocol::ResolvePairs(p);
  EXPECT_EQ(session::CheckMovies(p, session::Viewer::kBrowser)
                .movies.at("catch/sad_one_ours_offset400.mp4")
                .frames,
            30);
  EXPECT_EQ(MakeCatchMovies(p, true).movies.present, 2);
  // A clip without sound: refused naming it.
  Movie("movies/ours/happy.mp4");
  fs::remove_all(dir_ / "set/catch");
  try {
    MakeCatchMovies(o);
    ADD_FAILURE() << "a clip without sound was copied out of sync";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("happy.mp4: has no sound"), std::string::npos) << e.what();
  }
  // No sound played: refused at the [catch] table's line.
  try {
    protocol::ReadProtocol(
        Protocol("pairs", "[catch]\nper_block = 1\nkind = \"offset\"\n").protocol);
    ADD_FAILURE() << "an offset catch trial without sound was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plays none: add [audio]"), std::string::npos) << e.what();
  }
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
