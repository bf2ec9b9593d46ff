#include "runner/protocol/audio_reader.h"

#include <cmath>

#include "facestudy/common/input_error.h"
#include "facestudy/common/number_text.h"
#include "runner/protocol/toml_fields.h"

namespace facestudy::protocol {

namespace {

int LineOf(const toml::table& t, const char* key, int fallback) {
  return t.get(key) ? fields::Line(*t.get(key)) : fallback;
}

SoundClip ParsePlay(const std::string& play, const std::string& file, int line, bool xab) {
  if (play == "left") return SoundClip::kLeft;
  if (play == "right") return SoundClip::kRight;
  if (play == "none") return SoundClip::kNone;
  if (play == "reference") {
    if (!xab)
      throw InputError(file, line,
                       "play = \"reference\" needs an XAB design ([design] kind = \"xab\"), "
                       "whose trials show a reference clip; a pairs design plays \"left\", "
                       "\"right\" or \"none\"");
    return SoundClip::kReference;
  }
  throw InputError(file, line,
                   "play = \"" + play +
                       "\": whose sound a trial plays is \"left\" or \"right\" (the clip on that "
                       "side), \"reference\" (an XAB design's reference clip) or \"none\"");
}

// A rating design's `play`: "rated" (the rated clip's sound; a DCR trial's reference plays
// silent) or "none".
SoundClip RatedPlay(const std::string& play, const std::string& file, int line) {
  if (play == "rated") return SoundClip::kLeft;
  if (play == "none") return SoundClip::kNone;
  throw InputError(file, line,
                   "play = \"" + play +
                       "\": a rating design plays the rated clip's sound (\"rated\") or none "
                       "(\"none\")");
}

}  // namespace

void ReadAudio(const toml::table& root, const std::string& file, Protocol& p) {
  if (!root.get("audio")) return;
  const toml::table& t = fields::Table(root, file, "audio", false);
  fields::OnlyKeys(t, file, "[audio]",
                   {"play", "device", "volume_db", "required", "headphone_check", "click"});
  if (p.design.mushra())
    throw InputError(file, fields::Line(t),
                     "[audio] goes with pairs, XAB, acr and dcr designs in this version: MUSHRA "
                     "trials play their clips without sound");
  AudioPlan a;
  a.given = true;
  a.line = fields::Line(t);
  const bool xab = p.design.xab();
  if (p.design.ratings())  // the rated clip is the trial's one (its left, on the page)
    a.play = RatedPlay(fields::Get<std::string>(t, file, "play", "rated"), file,
                       LineOf(t, "play", a.line));
  else
    a.play = ParsePlay(fields::Get<std::string>(t, file, "play", xab ? "reference" : "left"), file,
                       LineOf(t, "play", a.line), xab);
  a.device = fields::Get<std::string>(t, file, "device", "");
  a.volume_db = fields::Get<double>(t, file, "volume_db", 0.0);
  if (!std::isfinite(a.volume_db) || a.volume_db < kMinVolumeDb || a.volume_db > kMaxVolumeDb)
    throw InputError(file, LineOf(t, "volume_db", a.line),
                     "volume_db = " + ReportNumber("%g", a.volume_db) + ": the level is " +
                         ReportNumber("%g", kMinVolumeDb) + " to +" +
                         ReportNumber("%g", kMaxVolumeDb) +
                         " dB (0 plays the movie's sound as it is)");
  a.required = fields::Get<bool>(t, file, "required", true);
  a.click = fields::Get<bool>(t, file, "click", false);
  a.headphone_check = fields::Get<std::string>(t, file, "headphone_check", "none");
  if (a.headphone_check != "none" && a.headphone_check != "woods2017")
    throw InputError(file, LineOf(t, "headphone_check", a.line),
                     "headphone_check = \"" + a.headphone_check +
                         "\": the check before an online study's trials is \"woods2017\" "
                         "(Woods et al. 2017's antiphase test) or \"none\"");
  p.audio = a;
}

}  // namespace facestudy::protocol
