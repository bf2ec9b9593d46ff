#include "stimuli/stimulus_set/catch_movies.h"

#include <cmath>
#include <cstdint>
#include <set>

#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "facestudy/common/number_text.h"
#include "facestudy/common/progress.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "media/file_digest.h"
#include "media/h264_writer.h"
#include "media/movie_reader.h"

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
  const auto frozen = e.frozen.find(want.condition);
  const auto digest = e.sha256.find(formats::FrozenDigestKey(want.condition));
  return fs::is_regular_file(target) && frozen != e.frozen.end() && frozen->second == want.target &&
         digest != e.sha256.end() && digest->second == video::FileSha256Hex(target);
}

// Writes `target`: `source`'s first frame, held for as many frames as `source` has, at
// its size and frame rate.
void WriteFrozen(const fs::path& source, const fs::path& target) {
  video::MovieReader reader(source, video::MovieReader::Pixels::kRgb24);
  std::vector<uint8_t> first;
  if (!reader.Next(&first)) throw InputError(source.string(), 0, "has no decodable frames");
  int frames = 1;
  while (reader.Next(nullptr)) ++frames;
  const double fps = reader.fps();
  const long whole = std::lround(fps);
  if (whole < 1 || std::abs(fps - static_cast<double>(whole)) > 1e-3 * fps)
    throw InputError(source.string(), 0,
                     "runs at " + NumberText("%g", fps) +
                         " fps: a frozen catch movie is written at a whole number of frames "
                         "per second only (re-import the set with --transcode --fps N)");
  video::H264Options o;
  o.width = reader.width(), o.height = reader.height(), o.fps = static_cast<int>(whole);
  o.crf = kFrozenCrf;
  fs::create_directories(target.parent_path());
  video::H264Mp4Writer writer(target, o);
  for (int f = 0; f < frames; ++f) writer.Add(first);
  writer.Finish();
}

}  // namespace

std::string FrozenMoviesSummary::BriefReport() const {
  std::string made_text = std::to_string(made) + " made";
  for (size_t i = 0; i < written.size(); ++i)
    made_text += (i == 0 ? " (" : ", ") + written[i] + (i + 1 == written.size() ? ")" : "");
  return "frozen catch movies: " + made_text + ", " + std::to_string(present) + " already there";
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
    const formats::ManifestExpression& e = ItemOf(m, want, set_dir, manifest_path.string());
    if (!seen.insert(want.target).second) continue;
    if (AlreadyThere(e, want, set_dir))
      ++s.present;
    else
      to_make.push_back(&want);
  }
  if (to_make.empty()) return s;
  Progress progress("catch movies", static_cast<int>(to_make.size()), quiet);
  for (const FrozenMovie* want : to_make) {
    const fs::path target = set_dir / want->target;
    WriteFrozen(set_dir / want->source, target);
    formats::ManifestExpression& e = ItemOf(m, *want, set_dir, manifest_path.string());
    e.frozen[want->condition] = want->target;
    e.sha256[formats::FrozenDigestKey(want->condition)] = video::FileSha256Hex(target);
    s.written.push_back(want->target);
    ++s.made;
    progress.Step(want->target);
  }
  progress.Finish();
  formats::WriteStimulusManifest(m, manifest_path);
  return s;
}

}  // namespace facestudy::stimulus_set
