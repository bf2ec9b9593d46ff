#pragma once
// A lab's own movies as a stimulus set (`facestudy import`): a conditions table names
// one movie per item and condition; every movie is read with libavformat/libavcodec
// (codec, frame rate, frames, size, SHA-256), copied (or re-encoded with --transcode)
// into the set, and described in a schema-2 manifest.json that every command reads.
//
// The conditions table (CSV, a header row):
//   item,condition,movie[,reference][,covariate...]
// - movie and reference: paths relative to the table's folder (or absolute);
// - reference: the item's reference clip (e.g. video of the captured actor), the same on
//   every row of the item, or empty on all of them;
// - any other column of numbers: a covariate of the item when it is the same on every
//   row of the item, else of the item and condition. Empty cells are missing values.
//   A column that holds text is left out with a warning.
// Conditions are listed in the order they first appear; every item has each of them.
//
// Without transcoding, the movies of one item must agree in frame count, and the whole
// set in frame rate and size (the runner shows a pair at one rate and size). With it,
// every movie is re-encoded to the target size (padded, aspect kept) and frame rate
// (media/transcode.h), and the item's movies must agree in frame count after that.
//
// Sound: every movie's is kept. A movie copied keeps its own stream, and the manifest
// records what it is (codec, rate, channels, duration, start relative to frame 0,
// loudness). A re-encoded one carries its sound as AAC-LC at 48 kHz, fitted to its
// pictures (an offset or a length that differs by more than a frame is said), levelled
// with `loudness_lufs` (movie_sound.h). A set whose movies have sound and lack it in part
// is warned of.
//
// Output (replacing an earlier stimulus set only, atomically): manifest.json,
// movies/<condition>/<file> and movies/reference/<file> (a row number is put before a
// file name that two items of one condition share).

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::stimulus_set {

struct MovieImportOptions {
  std::filesystem::path conditions;  // the conditions table (.csv)
  std::filesystem::path out;         // the stimulus-set folder to write
  bool transcode = false;
  int fps = 0;                // with transcode: the frame rate; 0: the first movie's
  int width = 0, height = 0;  // with transcode: the size (`size`, even); 0: the first movie's
  bool quiet = false;         // no progress lines
  // With transcode: the integrated loudness (EBU R128, LUFS, -70 to 0) every movie's sound
  // is levelled to; NaN: each keeps its own.
  double loudness_lufs = std::nan("");
  // With transcode: for each offset here (ms each, -5000 to 5000, not 0) and each condition c, a
  // condition "c+200ms" ("c-120ms") of the same movies with their sound that much later
  // (earlier), for studies of sensitivity to asynchrony.
  std::vector<double> audio_offset = {};

  // Empty when valid, else the problem (naming the Options field: OptionField).
  std::string Problem() const;
};

struct MovieImportSummary {
  int items = 0, conditions = 0, movies = 0, transcoded = 0;
  int with_sound = 0;  // files written with sound (movies and references)
  int remuxed = 0;     // copies rewritten with their index (moov) first, not re-encoded
  double loudness_lufs = std::nan("");  // levelled to, or NaN
  int fps = 0, width = 0, height = 0;
  double seconds_total = 0;
  std::vector<std::string> warnings;
  std::string BriefReport() const;
};

// Throws InputError naming the table and its line for: a missing column, a movie that
// is absent or no movie, two rows of one item and condition, an item with one
// condition or without one of the set's conditions, a reference that differs between
// the rows of an item, movies that disagree (without transcode), a frame rate that
// cannot be mapped exactly (with it). Nothing is written then.
MovieImportSummary ImportMovies(const MovieImportOptions& options);

}  // namespace facestudy::stimulus_set
