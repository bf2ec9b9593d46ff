#include "runner/session/movie_check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "facestudy/common/input_error.h"
#include "facestudy/common/number_text.h"
#include "media/probe.h"

namespace facestudy::session {

namespace fs = std::filesystem;

namespace {

// What a browser needs of a movie beyond what the lab needs; "" when it has it.
std::string BrowserProblem(const video::MovieInfo& info) {
  if (info.codec != "h264") return "is " + info.codec + ", not H.264";
  if (info.pixel_format != "yuv420p")
    return "is H.264 " + info.pixel_format + ", which browsers do not decode (need yuv420p)";
  if (!info.faststart)
    return "has its index (moov) after the media, which a browser cannot play as it arrives: "
           "import the set again with facestudy import (it rewrites such movies with their "
           "index first, without re-encoding)";
  return "";
}

// An XAB trial loops its three clips together: the reference must have the frames of
// both candidates, or one clip would wrap before the others.
void CheckLockstep(const protocol::Protocol& p, const protocol::Pair& pair,
                   const CheckedMovies& checked) {
  const int ref = checked.movies.at(pair.reference).frames;
  for (const std::string& movie : {pair.movie_a, pair.movie_b}) {
    const int n = checked.movies.at(movie).frames;
    if (n != ref)
      throw InputError((p.stimuli / pair.reference).string(), 0,
                       "the reference clip of '" + pair.expression + "' has " +
                           std::to_string(ref) + " frames and " + movie + " has " +
                           std::to_string(n) +
                           ": an XAB trial plays all three in lockstep, so they must have the "
                           "same frame count");
  }
}

struct ClipSize {
  fs::path path;
  int width = 0, height = 0;
};

std::string SizeText(const ClipSize& c) {
  return std::to_string(c.width) + " x " + std::to_string(c.height) + " pixels";
}

// Every clip of a study has one size. The size most clips have is the study's, and the
// first clip of another is named; where no size has more clips than another (one pair of
// two sizes), both clips are named, as neither is the odd one.
void CheckOneSize(const std::vector<ClipSize>& sizes, CheckedMovies& out) {
  std::map<std::pair<int, int>, int> count;
  for (const ClipSize& c : sizes) ++count[{c.width, c.height}];
  std::pair<int, int> common{0, 0};
  int most = 0, ties = 0;
  for (const auto& [size, n] : count) {
    if (n > most)
      most = n, common = size, ties = 1;
    else if (n == most)
      ++ties;
  }
  out.width = common.first, out.height = common.second;
  if (count.size() <= 1) return;
  const auto odd = std::find_if(sizes.begin(), sizes.end(), [&](const ClipSize& c) {
    return std::pair{c.width, c.height} != common;
  });
  if (ties > 1) {
    const auto first = std::find_if(sizes.begin(), sizes.end(), [&](const ClipSize& c) {
      return std::pair{c.width, c.height} == common;
    });
    throw InputError(odd->path.string(), 0,
                     "is " + SizeText(*odd) + " and " + first->path.filename().string() + " is " +
                         SizeText(*first) + ": the clips of a study must have one size");
  }
  throw InputError(odd->path.string(), 0,
                   "is " + SizeText(*odd) + "; the other clips are " +
                       std::to_string(common.first) + " x " + std::to_string(common.second));
}

// InputError unless `path` is a file: for a frozen catch trial's clip, what makes it.
void RequireFile(const fs::path& path, const std::string& catch_copy) {
  if (fs::is_regular_file(path)) return;
  if (!catch_copy.empty() && !fs::exists(path))
    throw InputError(path.string(), 0,
                     "is missing: it is a catch trial's clip " +
                         std::string(catch_copy == protocol::kOffsetCondition
                                         ? "with its pictures 400 ms behind its sound"
                                         : "frozen on its first frame") +
                         ", which `facestudy catch` makes in the stimulus set (run, serve and "
                         "simulate with a window make it too)");
  throw InputError(path.string(), 0, "is not a movie file");
}

}  // namespace

std::vector<const protocol::Pair*> ShownPairs(const protocol::Protocol& p) {
  std::vector<const protocol::Pair*> out;
  for (const auto* pairs : {&p.pairs, &p.catch_pairs})
    for (const protocol::Pair& pair : *pairs) out.push_back(&pair);
  return out;
}

CheckedMovies CheckMovies(const protocol::Protocol& p, Viewer viewer) {
  CheckedMovies out;
  std::vector<ClipSize> sizes;  // in the order of the pairs
  const fs::path root = fs::weakly_canonical(p.stimuli);
  for (const protocol::Pair* shown : ShownPairs(p)) {
    const protocol::Pair& pair = *shown;
    for (const std::string& movie : pair.movies()) {
      if (out.movies.count(movie)) continue;
      const fs::path path = p.stimuli / movie;
      const bool copy = (pair.condition_b == protocol::kFrozenCondition ||
                         pair.condition_b == protocol::kOffsetCondition) &&
                        movie == pair.movie_b;
      RequireFile(path, copy ? pair.condition_b : std::string());
      const fs::path real = fs::canonical(path);
      const auto rel = real.lexically_relative(root);
      if (viewer == Viewer::kBrowser && (rel.empty() || *rel.begin() == ".."))
        throw InputError(path.string(), 0, "leads out of the stimulus folder (a link): refused");
      const video::MovieInfo info = video::ProbeMovie(real);
      if (info.frames < 1) throw InputError(path.string(), 0, "has no decodable frames");
      if (viewer == Viewer::kBrowser) {
        const std::string problem = BrowserProblem(info);
        if (!problem.empty())
          throw InputError(path.string(), 0, problem + "; a browser cannot play it in lockstep");
      }
      if (!(std::abs(info.fps - p.movie_fps) <= 1e-3 * p.movie_fps))
        throw InputError(path.string(), 0,
                         "is " + NumberText("%g", info.fps) + " fps, and " + p.file.string() +
                             " has movie_fps = " + std::to_string(p.movie_fps));
      sizes.push_back({path, info.width, info.height});
      out.movies[movie] = {real, info.frames};
    }
    if (!pair.reference.empty()) CheckLockstep(p, pair, out);
  }
  CheckOneSize(sizes, out);
  return out;
}

}  // namespace facestudy::session
