#include "stimuli/stimulus_set/movie_import.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "facestudy/common/number_text.h"
#include "facestudy/common/option_field.h"
#include "facestudy/common/progress.h"
#include "facestudy/common/stopwatch.h"
#include "facestudy/common/version.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "media/file_digest.h"
#include "media/probe.h"
#include "media/transcode.h"
#include "stimuli/stimulus_set/import_clips.h"

namespace facestudy::stimulus_set {

namespace fs = std::filesystem;

namespace {

const char* kRequired[] = {"item", "condition", "movie"};

using Row = ImportRow;
using Clip = ImportClip;
using Table = ImportTable;

fs::path Resolve(const fs::path& table, const std::string& cell) {
  const fs::path p(cell);
  return p.is_absolute() ? p : table.parent_path() / p;
}

// Rows, labels and the uniqueness of (item, condition).
Table ReadTable(const fs::path& file, std::vector<std::string>& warnings) {
  Table t{ReadCsvTable(file), {}, {}, {}, {}};
  const CsvTable& csv = t.csv;
  csv.Require({kRequired[0], kRequired[1], kRequired[2]});
  const int ref = csv.Column("reference");
  std::set<std::pair<std::string, std::string>> seen;
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    const auto& cells = csv.rows[r];
    Row row{cells[csv.Column("item")], cells[csv.Column("condition")], {}, {}, csv.lines[r]};
    CheckLabel(row.item, "item", csv.file, row.line);
    CheckLabel(row.condition, "condition", csv.file, row.line);
    if (row.condition == formats::kReferenceKey)
      throw InputError(csv.file, row.line,
                       "a condition may not be called 'reference' (the reference clip goes "
                       "in the reference column)");
    const std::string& movie = cells[csv.Column("movie")];
    if (movie.empty()) throw InputError(csv.file, row.line, "movie is empty");
    row.movie = Resolve(file, movie);
    if (ref >= 0 && !cells[ref].empty()) row.reference = Resolve(file, cells[ref]);
    if (!seen.insert({row.item, row.condition}).second)
      throw InputError(csv.file, row.line,
                       "repeats item '" + row.item + "' in condition '" + row.condition +
                           "': one movie per item and condition");
    for (auto* list : {&t.items, &t.conditions}) {
      const std::string& v = list == &t.items ? row.item : row.condition;
      if (std::find(list->begin(), list->end(), v) == list->end()) list->push_back(v);
    }
    t.rows.push_back(row);
  }
  if (t.rows.empty()) throw InputError(csv.file, 1, "has no rows: no movie to import");
  for (size_t c = 0; c < csv.header.size(); ++c) {
    const std::string& name = csv.header[c];
    if (name == "item" || name == "condition" || name == "movie" || name == "reference") continue;
    bool numeric = true;
    for (size_t r = 0; r < csv.rows.size() && numeric; ++r) {
      const std::string& v = csv.rows[r][c];
      char* end = nullptr;
      numeric = v.empty() || (std::strtod(v.c_str(), &end), end && *end == 0);
    }
    if (numeric)
      t.covariates.push_back(name);
    else
      warnings.push_back(csv.file + ": column '" + name + "' holds text: not a covariate");
  }
  return t;
}

// Every item has every condition (and so two or more) and one reference.
void CheckItems(const Table& t) {
  const std::string& file = t.csv.file;
  for (const std::string& item : t.items) {
    std::set<std::string> has;
    const Row* first = nullptr;
    for (const Row& r : t.rows) {
      if (r.item != item) continue;
      if (!first) first = &r;
      has.insert(r.condition);
      if (r.reference != first->reference)
        throw InputError(file, r.line,
                         "item '" + item + "' names another reference than on line " +
                             std::to_string(first->line) + ": one reference clip per item");
    }
    if (has.size() < 2)
      throw InputError(file, first->line,
                       "item '" + item + "' has one condition only: nothing to compare it with");
    for (const std::string& c : t.conditions)
      if (!has.count(c))
        throw InputError(file, first->line,
                         "item '" + item + "' has no movie of condition '" + c +
                             "': every item needs one in each condition");
  }
}

// Probes every movie and reference once (decoding every frame) and takes its SHA-256.
std::map<fs::path, Clip> ReadClips(const Table& t, bool quiet) {
  std::map<fs::path, Clip> clips;
  std::vector<std::pair<fs::path, int>> todo;
  for (const Row& r : t.rows)
    for (const fs::path& p : {r.movie, r.reference})
      if (!p.empty() && !clips.count(p)) clips[p].line = r.line, todo.push_back({p, r.line});
  Progress progress("import", static_cast<int>(todo.size()), quiet);
  for (const auto& [path, line] : todo) {
    if (!fs::is_regular_file(path))
      throw InputError(t.csv.file, line, "movie '" + path.string() + "' is absent");
    try {
      Clip& c = clips[path];
      c.info = video::ProbeMovie(path);
      if (c.info.frames == 0) throw InputError(path.string(), 0, "holds no video frame");
      c.sha256 = video::FileSha256Hex(path);
    } catch (const InputError& e) {
      throw InputError(
          t.csv.file, line,
          "movie '" + path.string() + "' is not a movie it can read (" + e.problem() + ")");
    }
    progress.Step(path.filename().string());
  }
  return clips;
}

std::string Describe(const video::MovieInfo& i) {
  return std::to_string(i.width) + "x" + std::to_string(i.height) + ", " +
         NumberText("%.3g", i.fps) + " fps, " + std::to_string(i.frames) + " frames";
}

// Without transcoding: one frame rate and size in the set, one frame count per item.
void CheckAgreement(const Table& t, const std::map<fs::path, Clip>& clips) {
  const Row& first = t.rows.front();
  const video::MovieInfo& set = clips.at(first.movie).info;
  std::map<std::string, const Row*> item_first;
  for (const Row& r : t.rows) {
    for (const fs::path& p : {r.movie, r.reference}) {
      if (p.empty()) continue;
      const video::MovieInfo& i = clips.at(p).info;
      const Row*& f = item_first[r.item];
      if (!f) f = &r;
      const video::MovieInfo& item = clips.at(f->movie).info;
      std::string why;
      if (std::abs(i.fps - set.fps) > 1e-3 * set.fps || i.width != set.width ||
          i.height != set.height)
        why = "the set's first movie (line " + std::to_string(first.line) + ", " + Describe(set) +
              ")";
      else if (i.frames != item.frames)
        why = "the item's movie on line " + std::to_string(f->line) + " (" + Describe(item) + ")";
      if (!why.empty())
        throw InputError(t.csv.file, r.line,
                         "movie '" + p.string() + "' (" + Describe(i) + ") disagrees with " + why +
                             ": give " + OptionField("transcode") + " (with " + OptionField("fps") +
                             " and " + OptionField("size") + " if need be) to re-encode the set");
    }
  }
}

}  // namespace

namespace {

// The covariate columns: of the item where a column is the same on all its rows (in
// every item), else of the item and condition.
void AddCovariates(const Table& t, formats::StimulusManifest& m) {
  const CsvTable& csv = t.csv;
  for (const std::string& name : t.covariates) {
    const int c = csv.Column(name);
    std::map<std::string, std::map<std::string, double>> values;  // item -> condition -> v
    bool per_item = true;
    for (size_t r = 0; r < csv.rows.size(); ++r) {
      const double v = CsvNumber(csv.rows[r][c], csv, r, name, true);
      if (std::isnan(v)) continue;
      auto& item = values[t.rows[r].item];
      if (!item.empty() && item.begin()->second != v) per_item = false;
      item[t.rows[r].condition] = v;
    }
    for (auto& e : m.expressions) {
      if (!values.count(e.name)) continue;
      if (per_item)
        e.covariates[name] = values[e.name].begin()->second;
      else
        e.condition_covariates[name] = values[e.name];
    }
  }
}

}  // namespace

std::string MovieImportOptions::Problem() const {
  if (!audio_offset.empty() && !transcode)
    return OptionField("audio_offset") + " makes copies with their sound shifted: give " +
           OptionField("transcode") + " too";
  for (size_t k = 0; k < audio_offset.size(); ++k) {
    const double d = audio_offset[k];
    if (!std::isfinite(d) || d == 0 || std::abs(d) > 5000)
      return OptionField("audio_offset") + " " + NumberText("%g", d) +
             " is not an offset from -5000 to 5000 ms other than 0";
    if (std::count(audio_offset.begin(), audio_offset.begin() + static_cast<long>(k), d))
      return OptionField("audio_offset") + " " + NumberText("%g", d) + " is given twice";
  }
  if (!std::isnan(loudness_lufs) && !transcode)
    return OptionField("loudness") + " re-encodes every movie's sound: give " +
           OptionField("transcode") + " too";
  if (!std::isnan(loudness_lufs) && !(loudness_lufs >= -70 && loudness_lufs <= 0))
    return OptionField("loudness") +
           " must be a loudness from -70 to 0 LUFS (listening tests "
           "use -23, EBU R128's, or -16 to -14 for online playback)";
  if (!transcode && (fps != 0 || width != 0 || height != 0))
    return OptionField("fps") + " and " + OptionField("size") + " set what " +
           OptionField("transcode") + " re-encodes to: give it too";
  if (fps < 0 || fps > 1000) return OptionField("fps") + " must be 1 to 1000";
  if ((width == 0) != (height == 0) || width < 0 || height < 0 || width % 2 || height % 2 ||
      width > 8192 || height > 8192)
    return OptionField("size") + " must be WxH in even numbers of pixels up to 8192 (H.264 in " +
           "yuv420p)";
  return {};
}

std::string MovieImportSummary::BriefReport() const {
  char b[256];
  std::snprintf(b, sizeof b,
                "%d items x %d conditions: %d movies (%d re-encoded), %dx%d at %d fps, in %.1f s\n",
                items, conditions, movies, transcoded, width, height, fps, seconds_total);
  std::string s = b;
  if (remuxed > 0)
    s += std::to_string(remuxed) + " of them rewritten with their index first (not re-encoded), " +
         "as a browser needs to play them as they arrive\n";
  if (with_sound > 0)
    s += std::to_string(with_sound) + " of the set's movies have sound" +
         (std::isnan(loudness_lufs)
              ? ""
              : ", levelled to " + NumberText("%.1f", loudness_lufs) + " LUFS") +
         "\n";
  return s;
}

MovieImportSummary ImportMovies(const MovieImportOptions& o) {
  const SteadyTime start = std::chrono::steady_clock::now();
  if (const std::string p = o.Problem(); !p.empty()) throw InputError("import", 0, p);
  MovieImportSummary sum;
  Table t = ReadTable(o.conditions, sum.warnings);
  CheckItems(t);
  const std::map<fs::path, Clip> clips = ReadClips(t, o.quiet);
  const video::MovieInfo& first = clips.at(t.rows.front().movie).info;
  if (!o.transcode) CheckAgreement(t, clips);
  video::TranscodeTarget target{o.width > 0 ? o.width : first.width / 2 * 2,
                                o.height > 0 ? o.height : first.height / 2 * 2,
                                o.fps > 0 ? o.fps : static_cast<int>(std::lround(first.fps))};
  AtomicFolder folder(o.out, "manifest.json");
  AddShiftedConditions(t, o.audio_offset);
  const std::map<ClipKey, std::string> placed = Placement(t, o.transcode);
  const Written written =
      WriteClips(placed, clips, folder.staging(), t.csv.file, o, target, sum.warnings);
  WarnOfSilentMovies(placed, written, sum.warnings);
  const std::map<ClipKey, int>& frames = written.frames;
  formats::StimulusManifest m;
  m.generator = std::string("facestudy import ") + kVersion;
  m.renderer = "imported from " + o.conditions.filename().string();
  m.conditions = t.conditions;
  m.fps = o.transcode ? target.fps : static_cast<int>(std::lround(first.fps));
  m.width = o.transcode ? target.width : first.width;
  m.height = o.transcode ? target.height : first.height;
  m.codec = o.transcode ? "h264" : first.codec;
  m.pixel_format = o.transcode ? "yuv420p" : first.pixel_format;
  for (const std::string& item : t.items) {
    formats::ManifestExpression e;
    e.name = item;
    for (const Row& r : t.rows) {
      if (r.item != item) continue;
      const ClipKey key{r.movie, r.shift_ms};
      e.movies[r.condition] = placed.at(key);
      e.sha256[r.condition] = video::FileSha256Hex(folder.staging() / placed.at(key));
      if (written.sound.count(key)) e.audio[r.condition] = written.sound.at(key);
      if (e.frames < 0) e.frames = frames.at(key);
      if (frames.at(key) != e.frames)
        throw InputError(t.csv.file, r.line,
                         "movie '" + r.movie.string() + "' has " + std::to_string(frames.at(key)) +
                             " frames after re-encoding, and the item's others " +
                             std::to_string(e.frames) + ": trim the movies to one length");
      if (!r.reference.empty()) {
        e.reference = placed.at({r.reference, 0});
        e.sha256[formats::kReferenceKey] = video::FileSha256Hex(folder.staging() / e.reference);
        if (written.sound.count({r.reference, 0}))
          e.audio[formats::kReferenceKey] = written.sound.at({r.reference, 0});
      }
    }
    e.duration_s = e.frames / static_cast<double>(m.fps);
    m.expressions.push_back(e);
  }
  AddCovariates(t, m);
  formats::WriteStimulusManifest(m, folder.staging() / "manifest.json");
  folder.Commit();
  sum.items = static_cast<int>(t.items.size());
  sum.conditions = static_cast<int>(t.conditions.size());
  sum.movies = static_cast<int>(t.rows.size());
  sum.transcoded = o.transcode ? static_cast<int>(placed.size()) : 0;
  sum.with_sound = static_cast<int>(written.sound.size());
  sum.remuxed = written.remuxed;
  sum.fps = m.fps, sum.width = m.width, sum.height = m.height;
  sum.loudness_lufs = o.loudness_lufs;
  sum.seconds_total = SecondsSince(start);
  return sum;
}

}  // namespace facestudy::stimulus_set
