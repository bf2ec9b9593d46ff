// The session's movie check names the clip that is wrong: of clips of two sizes, the one
// whose size the others do not share, and both clips of a pair that disagree; the catch
// trials' clips are checked with the others.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "facestudy/common/input_error.h"
#include "media/h264_writer.h"
#include "runner/session/movie_check.h"
#include "tests/temp_dir.h"

namespace facestudy::session {
namespace {

class MovieCheckTest : public test::TempDir {
 protected:
  // A 3-frame grey movie of w x h pixels at 30 fps, `name` in the test's folder.
  void Movie(const std::string& name, int w, int h) {
    video::H264Mp4Writer m(dir_ / name, {w, h, 30, 30, "ultrafast", 1});
    for (int f = 0; f < 3; ++f) m.Add(std::vector<uint8_t>(static_cast<size_t>(w * h * 3), 128));
    m.Finish();
  }
  // A protocol of the pairs (item, movie_a, movie_b) over this folder's movies.
  protocol::Protocol Pairs(const std::vector<std::vector<std::string>>& pairs) {
    protocol::Protocol p;
    p.file = dir_ / "study.toml";
    p.stimuli = dir_;
    p.movie_fps = 30;
    for (const auto& q : pairs) p.pairs.push_back({q[0], q[1], q[2]});
    return p;
  }
  std::string ErrorOf(const protocol::Protocol& p) {
    try {
      CheckMovies(p, Viewer::kLab);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(MovieCheckTest, NamesTheClipWhoseSizeNoOtherHasEvenWhenItComesSecond) {
  Movie("happy_A.mp4", 64, 48), Movie("happy_B.mp4", 64, 48);
  Movie("sad_A.mp4", 64, 48), Movie("sad_B.mp4", 80, 48);
  const std::string e =
      ErrorOf(Pairs({{"happy", "happy_A.mp4", "happy_B.mp4"}, {"sad", "sad_A.mp4", "sad_B.mp4"}}));
  EXPECT_NE(e.find("sad_B.mp4: is 80 x 48 pixels; the other clips are 64 x 48"), std::string::npos)
      << e;
  // The odd clip first in the list: still the odd one named, not the three after it.
  Movie("odd.mp4", 96, 48);
  const std::string first =
      ErrorOf(Pairs({{"happy", "odd.mp4", "happy_B.mp4"}, {"sad", "sad_A.mp4", "happy_A.mp4"}}));
  EXPECT_NE(first.find("odd.mp4: is 96 x 48 pixels; the other clips are 64 x 48"),
            std::string::npos)
      << first;
}

TEST_F(MovieCheckTest, APairOfTwoSizesNamesBothClips) {
  Movie("a.mp4", 64, 48), Movie("b.mp4", 80, 48);
  const std::string e = ErrorOf(Pairs({{"item", "a.mp4", "b.mp4"}}));
  EXPECT_NE(e.find("is 80 x 48 pixels and a.mp4 is 64 x 48 pixels: the clips of a study must "
                   "have one size"),
            std::string::npos)
      << e;
}

TEST_F(MovieCheckTest, ClipsOfOneSizePassWithThatSize) {
  Movie("a.mp4", 64, 48), Movie("b.mp4", 64, 48);
  const CheckedMovies c = CheckMovies(Pairs({{"item", "a.mp4", "b.mp4"}}), Viewer::kLab);
  EXPECT_EQ(c.width, 64);
  EXPECT_EQ(c.height, 48);
  EXPECT_EQ(c.movies.at("b.mp4").frames, 3);
}

// The catch trials' clips are the session's too: checked, sized and counted as the
// design's, after them; a frozen copy not yet made is named as what it is.
TEST_F(MovieCheckTest, TheCatchTrialsClipsAreCheckedAfterTheDesignsAndAMissingFrozenOneIsNamed) {
  Movie("happy_A.mp4", 64, 48), Movie("happy_B.mp4", 64, 48);
  protocol::Protocol p = Pairs({{"happy", "happy_A.mp4", "happy_B.mp4"}});
  p.catch_pairs.push_back(
      {"happy", "happy_A.mp4", "catch/happy_A_frozen.mp4", "A", protocol::kFrozenCondition});
  const std::string missing = ErrorOf(p);
  EXPECT_NE(missing.find("catch/happy_A_frozen.mp4: is missing: it is a catch trial's clip "
                         "frozen on its first frame, which `facestudy catch` makes"),
            std::string::npos)
      << missing;
  std::filesystem::create_directories(dir_ / "catch");
  Movie("catch/happy_A_frozen.mp4", 80, 48);  // of another size than the pair it joins
  const std::string size = ErrorOf(p);
  EXPECT_NE(size.find("happy_A_frozen.mp4: is 80 x 48 pixels; the other clips are 64 x 48"),
            std::string::npos)
      << size;
  Movie("catch/happy_A_frozen.mp4", 64, 48);
  const CheckedMovies c = CheckMovies(p, Viewer::kLab);
  ASSERT_EQ(c.movies.count("catch/happy_A_frozen.mp4"), 1u);
  EXPECT_EQ(c.movies.at("catch/happy_A_frozen.mp4").frames, 3);
  EXPECT_EQ(c.movies.size(), 3u);
  // In the order the web server numbers them: the design's pairs, then the catch pairs.
  const std::vector<const protocol::Pair*> shown = ShownPairs(p);
  ASSERT_EQ(shown.size(), 2u);
  EXPECT_EQ(shown[0], &p.pairs[0]);
  EXPECT_EQ(shown[1], &p.catch_pairs[0]);
}

}  // namespace
}  // namespace facestudy::session
