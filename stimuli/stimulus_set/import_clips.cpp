#include "stimuli/stimulus_set/import_clips.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "facestudy/common/ascii.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/number_text.h"
#include "facestudy/common/progress.h"
#include "media/remux.h"
#include "stimuli/stimulus_set/movie_sound.h"

namespace facestudy::stimulus_set {

namespace fs = std::filesystem;

std::string ShiftedCondition(const std::string& condition, double shift_ms) {
  return condition + (shift_ms > 0 ? "+" : "") + NumberText("%g", shift_ms) + "ms";
}

void AddShiftedConditions(ImportTable& t, const std::vector<double>& offsets_ms) {
  const std::vector<ImportRow> rows = t.rows;
  const std::vector<std::string> conditions = t.conditions;
  for (const double shift : offsets_ms)
    for (const std::string& c : conditions) {
      const std::string name = ShiftedCondition(c, shift);
      if (std::find(t.conditions.begin(), t.conditions.end(), name) != t.conditions.end())
        throw InputError(t.csv.file, rows.front().line,
                         "has a condition '" + name + "' already: the sound shifted by " +
                             NumberText("%g", shift) + " ms would take its name");
      t.conditions.push_back(name);
      for (ImportRow r : rows) {
        if (r.condition != c) continue;
        r.condition = name, r.shift_ms = shift;
        t.rows.push_back(r);
      }
    }
}

std::map<ClipKey, std::string> Placement(const ImportTable& t, bool transcode) {
  std::map<ClipKey, std::string> out;
  std::set<std::string> taken;
  auto place = [&](const ClipKey& key, const std::string& folder, int line) {
    if (key.movie.empty() || out.count(key)) return;
    fs::path name = key.movie.filename();
    if (transcode) name.replace_extension(".mp4");
    std::string rel = "movies/" + folder + "/" + name.string();
    if (taken.count(rel))
      rel = "movies/" + folder + "/" + std::to_string(line) + "_" + name.string();
    taken.insert(rel);
    out[key] = rel;
  };
  for (const ImportRow& r : t.rows) place({r.movie, r.shift_ms}, r.condition, r.line);
  for (const ImportRow& r : t.rows) place({r.reference, 0}, formats::kReferenceKey, r.line);
  return out;
}

Written WriteClips(const std::map<ClipKey, std::string>& placed,
                   const std::map<fs::path, ImportClip>& clips, const fs::path& root,
                   const std::string& table, const MovieImportOptions& o,
                   const video::TranscodeTarget& target, std::vector<std::string>& warnings) {
  Written out;
  Progress progress(o.transcode ? "transcode" : "copy", static_cast<int>(placed.size()), o.quiet);
  // In the table's order, so that a refusal names the first row it concerns.
  std::vector<std::pair<ClipKey, std::string>> order(placed.begin(), placed.end());
  std::stable_sort(order.begin(), order.end(), [&](const auto& x, const auto& y) {
    return clips.at(x.first.movie).line < clips.at(y.first.movie).line;
  });
  for (const auto& [key, rel] : order) {
    const fs::path& src = key.movie;
    const fs::path dst = root / rel;
    fs::create_directories(dst.parent_path());
    const video::MovieInfo& info = clips.at(src).info;
    try {
      std::optional<MovieSound> sound;
      if (o.transcode) {
        const int frames =
            video::TranscodedFrames(info.frames, video::MapFrameRate(info.fps, target.fps));
        sound = ReencodedMovieSound(src, frames, target.fps, o.loudness_lufs, key.shift_ms);
        if (!sound && key.shift_ms != 0)
          throw InputError(src.string(), 0,
                           "has no sound to shift by " + NumberText("%g", key.shift_ms) + " ms");
        out.frames[key] = video::TranscodeMovie(src, dst, target, sound ? sound->sound : nullptr);
        if (sound) sound->entry.loudness_lufs = MeasureWritten(dst);  // as encoded
      } else {
        sound = CopiedMovieSound(src);
        // A browser plays an MP4 as it arrives only with its index first: rewritten so,
        // its streams copied (not re-encoded), where it has it after the media.
        const bool mp4 =
            HasExtension(src, ".mp4") || HasExtension(src, ".m4v") || HasExtension(src, ".mov");
        if (mp4 && !info.faststart) {
          video::RemuxFaststart(src, dst);
          ++out.remuxed;
        } else {
          fs::copy_file(src, dst);
        }
        out.frames[key] = info.frames;
      }
      if (sound) {
        out.sound[key] = sound->entry;
        warnings.insert(warnings.end(), sound->warnings.begin(), sound->warnings.end());
      }
    } catch (const InputError& e) {
      throw InputError(table, clips.at(src).line, "movie '" + src.string() + "': " + e.problem());
    }
    progress.Step(src.filename().string());
  }
  return out;
}

void WarnOfSilentMovies(const std::map<ClipKey, std::string>& placed, const Written& w,
                        std::vector<std::string>& warnings) {
  if (w.sound.empty() || w.sound.size() == placed.size()) return;
  std::string silent;
  int n = 0;
  for (const auto& [key, rel] : placed)
    if (!w.sound.count(key) && n++ < 5) silent += (silent.empty() ? "" : ", ") + rel;
  warnings.push_back(std::to_string(placed.size() - w.sound.size()) + " of " +
                     std::to_string(placed.size()) + " movies have no sound (" + silent +
                     (n > 5 ? ", ..." : "") + "): their trials play silent");
}

}  // namespace facestudy::stimulus_set
