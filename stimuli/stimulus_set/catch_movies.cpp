#include "stimuli/stimulus_set/catch_movies.h"

#include <cmath>
#include <cstdint>
#include <set>

#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "facestudy/common/number_text.h"
#include "facestudy/common/progress.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "media/audio_track.h"
#include "media/file_digest.h"
#include "media/h264_writer.h"
#include "media/movie_reader.h"
#include "stimuli/stimulus_set/anchor_movies.h"

namespace facestudy::stimulus_set {

namespace fs = std::filesystem;

namespace {

// The still is a copy of a frame that was decoded once already: encoded a little finer
// than the set's movies (crf 16), so that it stays within a few levels of that frame.
constexpr int kFrozenCrf = 12;

// The manifest's item of `want`, after checking its item, condition and paths.
formats::ManifestExpression& ItemOf(formats::StimulusManifest& m, const FrozenMovie& want,
                                    const fs::path& set_dir, const std::string& manifest) {
  formats::ManifestExpression* e = nullptr;
  for (auto& x : m.expressions)
    if (x.name == want.item) e = &x;
  if (!e)
    throw InputError(manifest, 0,
                     "has no item '" + want.item + "', of which a frozen catch movie is wanted");
  if (!e->movies.count(want.condition))
    throw InputError(
        manifest, 0,
        "item '" + want.item + "' has no movie in condition '" + want.condition + "' to freeze");
  Under(set_dir, want.source, "the movie to freeze", manifest);
  Under(set_dir, want.target, "the frozen movie", manifest);
  return *e;
}

// True when the item records `want`'s target with the digest the file has now.
bool AlreadyThere(const formats::ManifestExpression& e, const FrozenMovie& want,
                  const fs::path& set_dir) {
  const fs::path target = set_dir / want.target;
  const bool anchor = !want.anchor.empty();
  const auto& made = anchor ? e.anchors : want.lag_ms > 0 ? e.offset : e.frozen;
  const auto frozen = made.find(anchor ? want.anchor : want.condition);
  const auto digest = e.sha256.find(anchor            ? formats::AnchorDigestKey(want.anchor)
                                    : want.lag_ms > 0 ? formats::OffsetDigestKey(want.condition)
                                                      : formats::FrozenDigestKey(want.condition));
  return fs::is_regular_file(target) && frozen != made.end() && frozen->second == want.target &&
         digest != e.sha256.end() && digest->second == video::FileSha256Hex(target);
}

// The encoding of a catch copy of the movie `reader` reads: its size and its whole frame
// rate (`what` names the copy for the message).
video::H264Options CopyOptions(const video::MovieReader& reader, const fs::path& source,
                               const char* what) {
  const double fps = reader.fps();
  const long whole = std::lround(fps);
  if (whole < 1 || std::abs(fps - static_cast<double>(whole)) > 1e-3 * fps)
    throw InputError(source.string(), 0,
                     "runs at " + NumberText("%g", fps) + " fps: " + what +
                         " is written at a whole number of frames per second only (re-import "
                         "the set with --transcode --fps N)");
  video::H264Options o;
  o.width = reader.width(), o.height = reader.height(), o.fps = static_cast<int>(whole);
  o.crf = kFrozenCrf;
  return o;
}

// Writes `target`: `source`'s first frame, held for as many frames as `source` has, at
// its size and frame rate.
void WriteFrozen(const fs::path& source, const fs::path& target) {
  video::MovieReader reader(source, video::MovieReader::Pixels::kRgb24);
  std::vector<uint8_t> first;
  if (!reader.Next(&first)) throw InputError(source.string(), 0, "has no decodable frames");
  int frames = 1;
  while (reader.Next(nullptr)) ++frames;
  const video::H264Options o = CopyOptions(reader, source, "a frozen catch movie");
  fs::create_directories(target.parent_path());
  video::H264Mp4Writer writer(target, o);
  for (int f = 0; f < frames; ++f) writer.Add(first);
  writer.Finish();
}

// Writes `target`: `source` with its pictures `lag_ms` behind its sound (rounded to whole
// frames; the first frame held that long, as many cut at the end), its sound as it is.
void WriteLagged(const fs::path& source, const fs::path& target, int lag_ms) {
  if (!video::ProbeAudio(source))
    throw InputError(source.string(), 0,
                     "has no sound: an offset catch movie shows the clip out of sync with its "
                     "sound (import the set's movies with their sound)");
  video::MovieReader reader(source, video::MovieReader::Pixels::kRgb24);
  int frames = 0;
  while (reader.Next(nullptr)) ++frames;
  video::H264Options o = CopyOptions(reader, source, "an offset catch movie");
  const int lag = static_cast<int>(std::lround(lag_ms * o.fps / 1000.0));
  if (frames <= lag)
    throw InputError(source.string(), 0,
                     "has " + std::to_string(frames) + " frames: an offset catch movie holds its " +
                         "first frame " + std::to_string(lag) + " frames, so it needs more");
  double start_s = 0;
  audio::Audio sound = video::DecodeAudio(source, video::kMovieAudioRateHz, &start_s);
  video::FitAudioToPictures(sound, start_s, static_cast<double>(frames) / o.fps, 1.0 / o.fps,
                            source.filename().string());
  o.audio = std::make_shared<const audio::Audio>(std::move(sound));
  reader.Rewind();
  std::vector<uint8_t> rgb;
  fs::create_directories(target.parent_path());
  video::H264Mp4Writer writer(target, o);
  if (!reader.Next(&rgb)) throw InputError(source.string(), 0, "has no decodable frames");
  for (int f = 0; f < lag; ++f) writer.Add(rgb);
  for (int f = lag; f < frames; ++f) {
    writer.Add(rgb);
    if (f + 1 < frames && !reader.Next(&rgb)) break;
  }
  writer.Finish();
}

}  // namespace

std::string FrozenMoviesSummary::BriefReport() const {
  std::string made_text = std::to_string(made) + " made";
  for (size_t i = 0; i < written.size(); ++i)
    made_text += (i == 0 ? " (" : ", ") + written[i] + (i + 1 == written.size() ? ")" : "");
  return std::string(anchors  ? "MUSHRA anchors"
                     : lagged ? "offset catch movies"
                              : "frozen catch movies") +
         ": " + made_text + ", " + std::to_string(present) + " already there";
}

FrozenMoviesSummary MakeFrozenMovies(const fs::path& set_dir,
                                     const std::vector<FrozenMovie>& wanted, bool quiet) {
  const fs::path manifest_path = set_dir / "manifest.json";
  formats::StimulusManifest m = formats::ReadStimulusManifest(manifest_path);
  // Every wish checked before anything is written; each target once.
  std::vector<const FrozenMovie*> to_make;
  std::set<std::string> seen;
  FrozenMoviesSummary s;
  for (const FrozenMovie& want : wanted) {
    s.lagged |= want.lag_ms > 0;
    s.anchors |= !want.anchor.empty();
    const formats::ManifestExpression& e = ItemOf(m, want, set_dir, manifest_path.string());
    if (!seen.insert(want.target).second) continue;
    if (AlreadyThere(e, want, set_dir))
      ++s.present;
    else
      to_make.push_back(&want);
  }
  if (to_make.empty()) return s;
  Progress progress(s.anchors ? "MUSHRA anchors" : "catch movies", static_cast<int>(to_make.size()),
                    quiet);
  for (const FrozenMovie* want : to_make) {
    const fs::path target = set_dir / want->target;
    formats::ManifestExpression& e = ItemOf(m, *want, set_dir, manifest_path.string());
    if (!want->anchor.empty()) {
      WriteAnchor(set_dir / want->source, target, want->anchor);
      e.anchors[want->anchor] = want->target;
      e.sha256[formats::AnchorDigestKey(want->anchor)] = video::FileSha256Hex(target);
    } else if (want->lag_ms > 0) {
      WriteLagged(set_dir / want->source, target, want->lag_ms);
      e.offset[want->condition] = want->target;
      e.sha256[formats::OffsetDigestKey(want->condition)] = video::FileSha256Hex(target);
    } else {
      WriteFrozen(set_dir / want->source, target);
      e.frozen[want->condition] = want->target;
      e.sha256[formats::FrozenDigestKey(want->condition)] = video::FileSha256Hex(target);
    }
    s.written.push_back(want->target);
    ++s.made;
    progress.Step(want->target);
  }
  progress.Finish();
  formats::WriteStimulusManifest(m, manifest_path);
  return s;
}

}  // namespace facestudy::stimulus_set
