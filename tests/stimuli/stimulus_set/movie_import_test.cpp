// facestudy import: a conditions table of movies written here by the H.264 writer
// becomes a stimulus set whose manifest (schema 2) names every condition, reference,
// digest and covariate; each kind of bad table is one InputError naming the table and
// its line, and leaves no folder behind.
#include "stimuli/stimulus_set/movie_import.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "media/file_digest.h"
#include "media/h264_writer.h"
#include "media/probe.h"
#include "tests/temp_dir.h"

namespace facestudy {
namespace {
namespace fs = std::filesystem;

class MovieImportTest : public test::TempDir {
 protected:
  // A w x h movie of `frames` frames at `fps`, its grey level `shade`.
  fs::path Movie(const std::string& name, int frames, int fps = 30, int w = 64, int h = 48,
                 uint8_t shade = 100) {
    video::H264Options o;
    o.width = w, o.height = h, o.fps = fps;
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    video::H264Mp4Writer writer(path, o);
    for (int i = 0; i < frames; ++i)
      writer.Add(
          std::vector<uint8_t>(static_cast<size_t>(w) * h * 3, static_cast<uint8_t>(shade + i)));
    writer.Finish();
    return path;
  }

  stimulus_set::MovieImportSummary Import(const std::string& table, bool transcode = false,
                                          int fps = 0, int w = 0, int h = 0) {
    stimulus_set::MovieImportOptions o;
    o.conditions = Write("conditions.csv", table);
    o.out = dir_ / "set", o.quiet = true;
    o.transcode = transcode, o.fps = fps, o.width = w, o.height = h;
    return stimulus_set::ImportMovies(o);
  }

  std::string ErrorOf(const std::string& table, bool transcode = false, int fps = 0) {
    try {
      Import(table, transcode, fps);
    } catch (const InputError& e) {
      EXPECT_FALSE(fs::exists(dir_ / "set")) << "a refused import left its folder";
      return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return "";
  }
};

TEST_F(MovieImportTest, ATableOfMoviesBecomesASchemaTwoStimulusSet) {
  for (const char* item : {"happy", "sad"})
    for (const char* c : {"ours", "base"}) Movie(std::string(c) + "/" + item + ".mp4", 12);
  Movie("actor/happy.mp4", 12), Movie("actor/sad.mp4", 12);
  const auto s = Import(
      "item,condition,movie,reference,speed,render_ms,note\n"
      "happy,ours,ours/happy.mp4,actor/happy.mp4,12.5,3,x\n"
      "happy,base,base/happy.mp4,actor/happy.mp4,12.5,1,y\n"
      "sad,ours,ours/sad.mp4,actor/sad.mp4,7,4,z\n"
      "sad,base,base/sad.mp4,actor/sad.mp4,7,,w\n");
  EXPECT_EQ(s.items, 2);
  EXPECT_EQ(s.conditions, 2);
  EXPECT_EQ(s.movies, 4);
  ASSERT_EQ(s.warnings.size(), 1u);  // the text column
  EXPECT_NE(s.warnings[0].find("'note' holds text"), std::string::npos);
  const formats::StimulusManifest m = formats::ReadStimulusManifest(dir_ / "set/manifest.json");
  EXPECT_EQ(m.conditions, (std::vector<std::string>{"ours", "base"}));
  EXPECT_EQ(m.fps, 30);
  EXPECT_EQ(m.width, 64);
  ASSERT_EQ(m.expressions.size(), 2u);
  const formats::ManifestExpression& happy = m.expressions[0];
  EXPECT_EQ(happy.Movie("ours"), "movies/ours/happy.mp4");
  EXPECT_EQ(happy.reference, "movies/reference/happy.mp4");
  EXPECT_EQ(happy.frames, 12);
  EXPECT_DOUBLE_EQ(happy.duration_s, 0.4);
  EXPECT_EQ(happy.sha256.at("ours"), video::FileSha256Hex(dir_ / "ours/happy.mp4"));
  EXPECT_EQ(happy.sha256.at("reference"), video::FileSha256Hex(dir_ / "actor/happy.mp4"));
  EXPECT_DOUBLE_EQ(happy.covariates.at("speed"), 12.5);  // the same on the item's rows
  EXPECT_DOUBLE_EQ(happy.condition_covariates.at("render_ms").at("base"), 1);
  EXPECT_EQ(m.expressions[1].condition_covariates.at("render_ms").count("base"), 0u);  // empty
  EXPECT_TRUE(fs::exists(dir_ / "set" / m.expressions[1].Movie("base")));
}

// A copied MP4 whose index follows the media (ffmpeg's default without +faststart) is
// rewritten with it first, its frames and bytes of video the same (not re-encoded), and
// that is said; one already faststart is copied byte for byte.
TEST_F(MovieImportTest, AMovieWithItsIndexLastIsRewrittenWithItFirst) {
  Movie("fast.mp4", 12);
  Movie("src.mp4", 12, 30, 64, 48, 50);
  const std::string cmd = "ffmpeg -v error -y -i '" + (dir_ / "src.mp4").string() +
                          "' -c copy -f mp4 '" + (dir_ / "slow.mp4").string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "ffmpeg (Debian's ffmpeg) is needed";
  ASSERT_FALSE(video::ProbeMovie(dir_ / "slow.mp4").faststart);
  const auto s = Import("item,condition,movie\nx,A,fast.mp4\nx,B,slow.mp4\n");
  EXPECT_EQ(s.remuxed, 1);
  EXPECT_NE(s.BriefReport().find("1 of them rewritten with their index first (not re-encoded)"),
            std::string::npos)
      << s.BriefReport();
  const formats::StimulusManifest m = formats::ReadStimulusManifest(dir_ / "set/manifest.json");
  std::vector<std::vector<uint8_t>> before, after;
  video::ProbeMovie(dir_ / "slow.mp4", &before);
  const video::MovieInfo i = video::ProbeMovie(dir_ / "set" / m.expressions[0].Movie("B"), &after);
  EXPECT_TRUE(i.faststart);
  EXPECT_EQ(i.frames, 12);
  EXPECT_EQ(before, after);  // the same decoded pixels: the stream was copied
  EXPECT_EQ(video::FileSha256Hex(dir_ / "fast.mp4"),
            video::FileSha256Hex(dir_ / "set" / m.expressions[0].Movie("A")));
}

TEST_F(MovieImportTest, TranscodingMapsRatesExactlyAndPadsToTheSize) {
  Movie("a.mp4", 20, 60, 64, 48), Movie("b.mp4", 5, 15, 32, 32), Movie("c.mp4", 10, 30, 64, 48);
  const auto s =
      Import("item,condition,movie\nx,A,a.mp4\nx,B,b.mp4\nx,C,c.mp4\n", true, 30, 80, 48);
  EXPECT_EQ(s.transcoded, 3);
  const formats::StimulusManifest m = formats::ReadStimulusManifest(dir_ / "set/manifest.json");
  EXPECT_EQ(m.codec, "h264");
  for (const char* c : {"A", "B", "C"}) {
    const video::MovieInfo i = video::ProbeMovie(dir_ / "set" / m.expressions[0].Movie(c));
    EXPECT_EQ(i.frames, 10) << c;  // 60 fps: every second frame; 15 fps: each one twice
    EXPECT_EQ(i.width, 80) << c;
    EXPECT_EQ(i.height, 48) << c;
    EXPECT_NEAR(i.fps, 30, 1e-6) << c;
    EXPECT_TRUE(i.faststart) << c;
  }
  fs::remove_all(dir_ / "set");
  EXPECT_NE(ErrorOf("item,condition,movie\nx,A,a.mp4\nx,B,c.mp4\n", true, 25)
                .find("conditions.csv:2: movie '"),
            std::string::npos);
  EXPECT_NE(ErrorOf("item,condition,movie\nx,A,a.mp4\nx,B,c.mp4\n", true, 25)
                .find("cannot be mapped exactly onto 25 fps"),
            std::string::npos);
}

TEST_F(MovieImportTest, EveryBadTableIsOneLineWithItsPlace) {
  Movie("a.mp4", 10), Movie("b.mp4", 10), Movie("short.mp4", 8), Movie("big.mp4", 10, 30, 80, 48);
  Write("text.mp4", "not a movie at all");
  const std::string head = "item,condition,movie\n";
  std::string e = ErrorOf("item,movie\nx,a.mp4\n");
  EXPECT_NE(e.find("conditions.csv:1: missing columns: condition"), std::string::npos) << e;
  e = ErrorOf(head + "x,A,a.mp4\nx,B,absent.mp4\n");
  EXPECT_NE(e.find("conditions.csv:3: movie '"), std::string::npos) << e;
  EXPECT_NE(e.find("absent.mp4' is absent"), std::string::npos) << e;
  e = ErrorOf(head + "x,A,a.mp4\nx,B,text.mp4\n");
  EXPECT_NE(e.find("conditions.csv:3: movie '"), std::string::npos) << e;
  EXPECT_NE(e.find("is not a movie"), std::string::npos) << e;
  e = ErrorOf(head + "x,A,a.mp4\nx,A,b.mp4\n");
  EXPECT_NE(e.find("conditions.csv:3: repeats item 'x' in condition 'A'"), std::string::npos) << e;
  e = ErrorOf(head + "x,A,a.mp4\ny,A,b.mp4\n");
  EXPECT_NE(e.find("conditions.csv:2: item 'x' has one condition only"), std::string::npos) << e;
  e = ErrorOf(head + "x,A,a.mp4\nx,B,b.mp4\ny,A,a.mp4\ny,C,b.mp4\n");
  EXPECT_NE(e.find("item 'x' has no movie of condition 'C'"), std::string::npos) << e;
  e = ErrorOf(head + "x,A,a.mp4\nx,B,short.mp4\n");
  EXPECT_NE(e.find("conditions.csv:3: movie '"), std::string::npos) << e;
  EXPECT_NE(e.find("(64x48, 30 fps, 8 frames) disagrees with the item's movie on line 2"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("`transcode`"), std::string::npos) << e;
  e = ErrorOf(head + "x,A,a.mp4\nx,B,big.mp4\n");
  EXPECT_NE(e.find("disagrees with the set's first movie"), std::string::npos) << e;
  e = ErrorOf("item,condition,movie,reference\nx,A,a.mp4,a.mp4\nx,B,b.mp4,b.mp4\n");
  EXPECT_NE(e.find("conditions.csv:3: item 'x' names another reference"), std::string::npos) << e;
  e = ErrorOf(head + "x,reference,a.mp4\nx,B,b.mp4\n");
  EXPECT_NE(e.find("may not be called 'reference'"), std::string::npos) << e;
}

TEST_F(MovieImportTest, ItReplacesOnlyAnEarlierStimulusSet) {
  Movie("a.mp4", 4), Movie("b.mp4", 4);
  fs::create_directories(dir_ / "set");
  Write("set/thesis.tex", "a user's own file");
  EXPECT_THROW(Import("item,condition,movie\nx,A,a.mp4\nx,B,b.mp4\n"), InputError);
  EXPECT_TRUE(fs::exists(dir_ / "set/thesis.tex"));
  fs::remove_all(dir_ / "set");
  Import("item,condition,movie\nx,A,a.mp4\nx,B,b.mp4\n");
  Import("item,condition,movie\nx,A,b.mp4\nx,B,a.mp4\n");  // an earlier set is replaced
  const auto m = formats::ReadStimulusManifest(dir_ / "set/manifest.json");
  EXPECT_EQ(m.expressions[0].sha256.at("A"), video::FileSha256Hex(dir_ / "b.mp4"));
}

}  // namespace
}  // namespace facestudy
