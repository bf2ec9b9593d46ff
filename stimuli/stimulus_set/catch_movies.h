#pragma once
// The clips of catch trials, made from a stimulus set's own movies and written into it: a
// movie frozen on its first frame ("which face moves?" has one right answer), or a movie
// whose pictures lag its sound ("which face is in sync with the voice?"). Each
// is an H.264 MP4 (yuv420p, faststart: what the window and a browser play) of the
// source's size, frame rate and frame count, every frame the source's first; it is
// recorded in the set's manifest.json under the item's `frozen` {condition: path} with
// its SHA-256 in `sha256` under "frozen:<condition>" (formats::FrozenDigestKey). A lagged
// copy keeps the source's frame count and its sound as it is (AAC-LC, 48 kHz, from frame
// 0), its pictures held on the first frame for the lag and cut as much at the end; it is
// recorded under `offset` and "offset:<condition>" (formats::OffsetDigestKey).
//
// What it does not do: choose which movies a study freezes or where they go (the
// protocol's catch pairs say so: runner/protocol/protocol.h, FrozenMoviePath).

#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::stimulus_set {

// One frozen movie wanted: paths relative to the stimulus set's folder.
struct FrozenMovie {
  std::string source;     // the movie whose first frame is held, e.g. movies/ours/happy.mp4
  std::string target;     // where the frozen copy goes, e.g. catch/happy_ours_frozen.mp4
  std::string item;       // the manifest's expression that gets it
  std::string condition;  // the condition of `source`: the key under `frozen`
  // > 0: not frozen but lagged: the pictures this many ms behind the sound, rounded to
  // whole frames (an "offset" catch clip; recorded under `offset`).
  int lag_ms = 0;
  // Not empty: not frozen but a MUSHRA anchor of this kind (anchor_movies.h), recorded
  // under the item's `anchors` and its digest under formats::AnchorDigestKey.
  std::string anchor = {};
};

struct FrozenMoviesSummary {
  int made = 0;                      // written (absent, or not the file the manifest records)
  int present = 0;                   // already there with the digest the manifest records
  std::vector<std::string> written;  // the targets made, in the order wanted
  bool lagged = false;               // the movies wanted were lagged copies (the report's word)
  bool anchors = false;              // ... or MUSHRA anchors
  // "frozen catch movies: 2 made (catch/a.mp4, catch/b.mp4), 1 already there" ("offset
  // catch movies" for lagged copies), no newline.
  std::string BriefReport() const;
};

// Makes each movie of `wanted` that `set_dir` lacks: one whose target file is absent, or
// that the manifest does not record for its item and condition with the target's current
// digest. The source is decoded once (its first frame kept, the rest counted); the copy
// is written under a temporary name and renamed (H264Mp4Writer), then manifest.json is
// rewritten atomically once, with every movie made. A target listed twice is made once.
// Progress ("catch movies") goes to the progress sink unless `quiet`. Throws InputError
// for a set without manifest.json, an item it lacks, a condition the item has no movie
// of, a path that leads out of the set, a source that cannot be decoded or has no frame
// (for a lagged copy: no sound, or fewer frames than the lag),
// or a frame rate that is not a whole number of frames per second (within 1e-3); nothing
// is recorded then, though the movies made before it stay (and are remade next time).
FrozenMoviesSummary MakeFrozenMovies(const std::filesystem::path& set_dir,
                                     const std::vector<FrozenMovie>& wanted, bool quiet = false);

}  // namespace facestudy::stimulus_set
