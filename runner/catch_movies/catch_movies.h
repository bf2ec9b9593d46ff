#pragma once
// The movies a protocol's catch trials need, made before any session shows them: for
// catch trials of kind "frozen", each item's clip in the design's first condition frozen
// on its first frame, written into the stimulus set at the path its catch pair names
// (protocol::FrozenMoviePath) and recorded in the set's manifest
// (stimulus_set::MakeFrozenMovies); for kind "offset", each such clip with its pictures
// protocol::kCatchOffsetMs behind its sound (protocol::OffsetMoviePath), made and
// recorded the same way. Catch trials of kind "identical" show the set's own
// clips, and a protocol without [catch] none: nothing is made for them. A MUSHRA design's
// anchors are made here too (AnchorMoviesOf, stimuli/stimulus_set/anchor_movies.h). `facestudy
// catch` is the explicit call; `run`, `serve` and `simulate --visual` make them before a session.
//
// This stage sits above the runner and the stimulus set (it includes both), as the demo
// does; neither includes it.

#include <filesystem>
#include <string>
#include <vector>

#include "runner/protocol/protocol.h"
#include "stimuli/stimulus_set/catch_movies.h"

namespace facestudy::catch_movies {

// The catch movies `p`'s catch pairs show (pairs resolved): for each pair whose second
// condition is protocol::kFrozenCondition, {its movie_a, its movie_b, item, condition_a},
// and for protocol::kOffsetCondition the same with lag_ms = protocol::kCatchOffsetMs.
// Empty for any other kind of catch trial and for a protocol without them.
std::vector<stimulus_set::FrozenMovie> FrozenMoviesOf(const protocol::Protocol& p);

// The anchors of a MUSHRA design `p` (pairs resolved): for each item and anchor kind,
// {its reference clip, protocol::AnchorMoviePath, item, reference, 0, kind}; empty for
// another design.
std::vector<stimulus_set::FrozenMovie> AnchorMoviesOf(const protocol::Protocol& p);

struct CatchMoviesSummary {
  std::string kind;               // the protocol's catch kind; empty: no [catch] table
  std::filesystem::path stimuli;  // the stimulus set written into
  stimulus_set::FrozenMoviesSummary movies;
  stimulus_set::FrozenMoviesSummary anchors;  // a MUSHRA design's (AnchorMoviesOf)
  // What was made, for the console: one line when a movie was written ("made 4 frozen
  // catch movies in <set>: ..."), none otherwise.
  std::vector<std::string> Notes() const;
  // `facestudy catch`'s report, no newline: the movies made and already there, or why a
  // protocol needs none.
  std::string BriefReport() const;
};

// Makes the frozen movies of `p` (pairs resolved) that its stimulus set lacks
// (FrozenMoviesOf, then stimulus_set::MakeFrozenMovies into p.stimuli); progress unless
// `quiet`. Writes nothing for a protocol that needs no movie. Throws what MakeFrozenMovies
// throws (InputError naming the set's manifest or the movie).
CatchMoviesSummary MakeCatchMovies(const protocol::Protocol& p, bool quiet = false);

struct CatchMoviesOptions {
  std::filesystem::path protocol;  // the protocol TOML
  std::filesystem::path stimuli;   // the stimulus set; empty: the protocol's own
  bool quiet = false;              // no progress lines
};

// `facestudy catch`: reads the protocol, resolves its pairs against `stimuli`
// (protocol::ResolvePairs) and makes its catch movies (MakeCatchMovies). Throws
// InputError for a bad protocol or set.
CatchMoviesSummary MakeCatchMovies(const CatchMoviesOptions& options);

}  // namespace facestudy::catch_movies
