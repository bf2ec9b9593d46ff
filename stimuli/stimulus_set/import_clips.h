#pragma once
// Internal to `facestudy import` (movie_import.cpp): the conditions table's rows, the
// movies as probed, the conditions of shifted sound (`audio_offset`), where each movie
// goes in the set, and writing them, copied or re-encoded, with their sound.

#include <compare>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "facestudy/common/csv.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "media/probe.h"
#include "media/transcode.h"
#include "stimuli/stimulus_set/movie_import.h"

namespace facestudy::stimulus_set {

struct ImportRow {
  std::string item, condition;
  std::filesystem::path movie, reference;  // as resolved against the table's folder
  int line = 0;
  double shift_ms = 0;  // a condition of shifted sound: the sound this much later, ms
};

// A movie as read: what the decoder found and the digest of its bytes.
struct ImportClip {
  video::MovieInfo info;
  std::string sha256;
  int line = 0;  // the first row that names it
};

struct ImportTable {
  CsvTable csv;
  std::vector<ImportRow> rows;
  std::vector<std::string> items, conditions, covariates;  // in order of appearance
};

// One file the set gets: a movie as it is, or with its sound shifted.
struct ClipKey {
  std::filesystem::path movie;
  double shift_ms = 0;
  auto operator<=>(const ClipKey&) const = default;
};

// The name of condition `condition` with its sound `shift_ms` later: "ours+200ms",
// "ours-120ms".
std::string ShiftedCondition(const std::string& condition, double shift_ms);

// Adds to `t`, for each offset (ms, after the table's own conditions, in the order given)
// and each of its conditions, the condition ShiftedCondition(c, offset): the same movies,
// their sound that much later (earlier for a negative offset). Throws InputError(table,
// line) for a name the table has already.
void AddShiftedConditions(ImportTable& t, const std::vector<double>& offsets_ms);

// Where each file goes in the set: movies/<condition>/<file> (or movies/reference/<file>),
// the row's line before a name two files would share.
std::map<ClipKey, std::string> Placement(const ImportTable& t, bool transcode);

// What WriteClips wrote of each file: its frames, and its sound (none: a silent movie).
struct Written {
  std::map<ClipKey, int> frames;
  std::map<ClipKey, formats::ManifestAudio> sound;
  int remuxed = 0;  // copies rewritten with their index first (media/remux.h)
};

// Copies or re-encodes every file of `placed` into `root` (a copied MP4 or MOV whose index
// follows the media rewritten with it first, its streams copied), each with its sound
// (re-encoded: fitted to its pictures, shifted, levelled to o.loudness_lufs); sound
// warnings go to `warnings`. Throws InputError(table, line) for a movie that does not
// transcode, or a shifted one without sound.
Written WriteClips(const std::map<ClipKey, std::string>& placed,
                   const std::map<std::filesystem::path, ImportClip>& clips,
                   const std::filesystem::path& root, const std::string& table,
                   const MovieImportOptions& o, const video::TranscodeTarget& target,
                   std::vector<std::string>& warnings);

// One warning when some of the set's movies have sound and others none.
void WarnOfSilentMovies(const std::map<ClipKey, std::string>& placed, const Written& w,
                        std::vector<std::string>& warnings);

}  // namespace facestudy::stimulus_set
