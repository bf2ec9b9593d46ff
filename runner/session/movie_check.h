#pragma once
// The one movie check of a session, for the lab window and the page alike, run before
// anything is shown or stored: every movie of the protocol's pairs exists, decodes (at
// least one frame), runs at the protocol's movie_fps (so each frame is held for the
// refreshes it should) and has the size of every other (so both sides of a pair are
// drawn at one scale). An XAB design's reference clips are checked the same way, and
// each has the frame count of both its candidates (all three loop together). The catch
// trials' clips (Protocol::catch_pairs: a frozen copy, or the reference as a candidate) are
// checked as the others are. For a browser, also:
// H.264 in yuv420p, its index (moov) before the media (faststart), and inside the stimulus folder
// once links are resolved.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "runner/protocol/protocol.h"

namespace facestudy::session {

struct CheckedMovie {
  std::filesystem::path path;  // the file, links resolved
  int frames = 0;
};

struct CheckedMovies {
  int width = 0, height = 0;                   // pixels, the same for all
  std::map<std::string, CheckedMovie> movies;  // by path relative to the set
};

enum class Viewer { kLab, kBrowser };

// Every pair a session of `p` may show, in the order their movies are checked and
// numbered (the web server's /movies/<n>.mp4): the design's pairs (p.pairs), then the
// catch trials' (p.catch_pairs). Pointers into `p`.
std::vector<const protocol::Pair*> ShownPairs(const protocol::Protocol& p);

// Inputs: a protocol with its pairs resolved. Throws InputError naming the movie and what
// is wrong with it, for the viewer given; a frozen catch movie not yet made is named as
// such (`facestudy catch` makes it).
CheckedMovies CheckMovies(const protocol::Protocol& p, Viewer viewer);

}  // namespace facestudy::session
