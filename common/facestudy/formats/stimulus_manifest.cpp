#include "facestudy/formats/stimulus_manifest.h"

#include <cmath>
#include <set>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/names.h"
#include "facestudy/common/number_text.h"
#include "facestudy/formats/json_fields.h"

namespace facestudy::formats {

using nlohmann::json;

namespace {

// String members of an object, by name, less `skip`.
std::map<std::string, std::string> StringMap(const JsonField& f, const std::string& skip = "") {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : f.Members())
    if (k != skip) out[k] = v.String();
  return out;
}

int OptionalInt(const JsonField& f, const std::string& key, int fallback) {
  if (!f.Has(key)) return fallback;
  const long long v = f.At(key).Integer();
  if (v < -1 || v > 1'000'000'000) f.At(key).Fail("is out of range");
  return static_cast<int>(v);
}

// Number members of an object, by name.
std::map<std::string, double> NumberMap(const JsonField& f) {
  std::map<std::string, double> out;
  for (const auto& [k, v] : f.Members()) out[k] = v.Number();
  return out;
}

// movies, reference, sha256, covariates: what schema 2 says of the item's clips.
void ReadClips(const JsonField& e, const std::vector<std::string>& conditions,
               ManifestExpression& x) {
  const JsonField movies = e.At("movies");
  for (const std::string& c : conditions) {
    x.movies[c] = movies.At(c).String();
    if (x.movies[c].empty()) movies.At(c).Fail("names an empty movie");
  }
  for (const auto& [k, v] : movies.Members())
    if (!x.movies.count(k))
      v.Fail("is a movie of a condition the set does not list in \"conditions\"");
  x.reference = e.String("reference", "");
  if (e.Has("frozen"))
    for (const auto& [c, v] : e.At("frozen").Members()) {
      if (!x.movies.count(c)) v.Fail("is a frozen movie of a condition the set does not list");
      x.frozen[c] = v.String();
      if (x.frozen[c].empty()) v.Fail("names an empty movie");
    }
  if (e.Has("offset"))
    for (const auto& [c, v] : e.At("offset").Members()) {
      if (!x.movies.count(c)) v.Fail("is an offset movie of a condition the set does not list");
      x.offset[c] = v.String();
      if (x.offset[c].empty()) v.Fail("names an empty movie");
    }
  if (e.Has("anchors"))
    for (const auto& [kind, v] : e.At("anchors").Members()) {
      x.anchors[kind] = v.String();
      if (x.anchors[kind].empty()) v.Fail("names an empty movie");
    }
  std::set<std::string> digested{kReferenceKey};  // the keys a digest may have
  for (const auto& [kind, movie] : x.anchors) digested.insert(AnchorDigestKey(kind));
  for (const auto& [c, movie] : x.movies) digested.insert(c);
  for (const auto& [c, movie] : x.frozen) digested.insert(FrozenDigestKey(c));
  for (const auto& [c, movie] : x.offset) digested.insert(OffsetDigestKey(c));
  if (e.Has("sha256"))
    for (const auto& [k, v] : e.At("sha256").Members()) {
      if (!digested.count(k)) v.Fail("is the digest of no movie of the item");
      x.sha256[k] = v.String();
      if (x.sha256[k].size() != 64) v.Fail("is not a SHA-256 digest (64 hex digits)");
    }
  if (e.Has("audio"))
    for (const auto& [k, v] : e.At("audio").Members()) {
      if (k != kReferenceKey && !x.movies.count(k)) v.Fail("is the sound of no movie of the item");
      ManifestAudio& a = x.audio[k];
      a.codec = v.String("codec", "");
      a.rate_hz = OptionalInt(v, "rate_hz", 0), a.channels = OptionalInt(v, "channels", 0);
      a.duration_s = v.Number("duration_s", std::nan(""));
      a.start_s = v.Number("start_s", std::nan(""));
      a.loudness_lufs = v.Number("loudness_lufs", std::nan(""));
      if (a.rate_hz < 0 || a.channels < 0 || a.duration_s < 0)
        v.Fail("has a negative rate, channel count or duration");
    }
  if (e.Has("covariates")) x.covariates = NumberMap(e.At("covariates"));
  if (e.Has("condition_covariates"))
    for (const auto& [name, per] : e.At("condition_covariates").Members()) {
      x.condition_covariates[name] = NumberMap(per);
      for (const auto& [c, v] : per.Members())
        if (!x.movies.count(c)) v.Fail("is a value of a condition the set does not list");
    }
}

ManifestExpression ReadExpression(const JsonField& e, const std::vector<std::string>& conditions) {
  ManifestExpression x;
  x.name = e.At("name").String();
  if (x.name.empty()) e.At("name").Fail("is empty");
  ReadClips(e, conditions, x);
  if (e.Has("gltf")) x.gltf = StringMap(e.At("gltf"));
  if (e.Has("weights")) {
    const JsonField w = e.At("weights");
    x.weights = StringMap(w, "head_pose");
    x.head_pose = w.String("head_pose", "");
  }
  x.take = e.String("take", "");
  if (e.Has("capture")) {
    x.capture_format = e.At("capture").String("format", "");
    x.capture_mapping = e.At("capture").String("mapping", "");
  }
  x.frames = OptionalInt(e, "frames", -1);
  x.duration_s = e.Number("duration_s", std::nan(""));
  x.head_speed_mm_s = e.Number("head_speed_mm_s", std::nan(""));
  x.mesh_difference_mm = e.Number("mesh_difference_mm", std::nan(""));
  if (e.Has("residual_mm_rms")) x.residual_mm_rms = NumberMap(e.At("residual_mm_rms"));
  if (e.Has("face_coverage_start")) x.face_coverage_start = NumberMap(e.At("face_coverage_start"));
  // Magnitudes (a duration, a speed, distances): NaN when absent, never negative.
  for (const auto& [key, v] : {std::pair<const char*, double>{"duration_s", x.duration_s},
                               {"head_speed_mm_s", x.head_speed_mm_s},
                               {"mesh_difference_mm", x.mesh_difference_mm}})
    if (v < 0) e.At(key).Fail("is negative (" + NumberText("%g", v) + "): it must be 0 or more");
  for (const auto& [technique, v] : x.residual_mm_rms)
    if (v < 0) e.At("residual_mm_rms").At(technique).Fail("is negative: it must be 0 or more");
  x.touches_border = e.Has("face_touches_frame_border") && e.At("face_touches_frame_border").Bool();
  x.peak_frame_120hz = OptionalInt(e, "peak_frame_120hz", -1);
  // The name is data; the files are paths inside the stimulus set, never out of it.
  CheckLabel(x.name, "expression name", e.file());
  std::vector<const std::string*> files{&x.reference, &x.head_pose};
  for (const auto* paths : {&x.movies, &x.frozen, &x.offset, &x.anchors, &x.gltf, &x.weights})
    for (const auto& [c, file] : *paths) files.push_back(&file);
  for (const std::string* rel : files)
    if (!rel->empty()) Under(".", *rel, "the file of '" + x.name + "'", e.file());
  return x;
}

// schema and conditions: schema 1 is A and B; schema 2 lists two or more labels.
void ReadConditions(const JsonField& top, StimulusManifest& m) {
  m.schema = static_cast<int>(top.Has("schema") ? top.At("schema").Integer() : 1);
  if (m.schema != 1 && m.schema != 2)
    top.At("schema").Fail("is " + std::to_string(m.schema) +
                          ": this program reads manifest schemas 1 and 2");
  if (m.schema == 1) {
    m.conditions = {"A", "B"};
    return;
  }
  const JsonField list = top.At("conditions");
  m.conditions = list.Strings();
  if (m.conditions.size() < 2) list.Fail("lists fewer than two conditions: nothing to compare");
  std::set<std::string> seen;
  for (size_t i = 0; i < m.conditions.size(); ++i) {
    const std::string& c = m.conditions[i];
    if (!IsValidLabel(c) || c == kReferenceKey)
      list.At(i).Fail("'" + c +
                      "' is not a condition name (1 to 64 printable characters, no "
                      "slash, not \"reference\")");
    if (!seen.insert(c).second) list.At(i).Fail("repeats the condition '" + c + "'");
  }
}

}  // namespace

const ManifestExpression* StimulusManifest::Find(const std::string& name) const {
  for (const auto& e : expressions)
    if (e.name == name) return &e;
  return nullptr;
}

StimulusManifest ReadStimulusManifest(const std::filesystem::path& path) {
  const json j = JsonField::Parse(path);
  const JsonField top(j, path.string(), "");
  if (!j.is_object() || !j.contains("expressions"))
    top.Fail("has no \"expressions\" array (not a stimulus manifest.json)");
  StimulusManifest m;
  m.generator = top.String("generator", "");
  m.codec = top.String("codec", m.codec);
  m.pixel_format = top.String("pixel_format", m.pixel_format);
  m.renderer = top.String("renderer", "");
  m.lighting = top.String("lighting", "");
  m.eyes = top.String("eyes", "");
  m.fps = OptionalInt(top, "fps", m.fps);
  if (m.fps <= 0 || m.fps > 1000) top.At("fps").Fail("is not a frame rate in 1..1000");
  m.width = OptionalInt(top, "width", 0);
  m.height = OptionalInt(top, "height", 0);
  m.motion_blur_subframes = OptionalInt(top, "motion_blur_subframes", 1);
  if (top.Has("basis")) m.basis = top.At("basis").Strings();
  ReadConditions(top, m);
  std::set<std::string> seen;
  for (const JsonField& e : top.At("expressions").Items()) {
    m.expressions.push_back(ReadExpression(e, m.conditions));
    if (!seen.insert(m.expressions.back().name).second)
      e.At("name").Fail("repeats the expression '" + m.expressions.back().name + "'");
  }
  return m;
}

namespace {

// Every field but the expressions, as written.
json SettingsJson(const StimulusManifest& m) {
  json j;
  j["schema"] = 2;
  j["conditions"] = m.conditions;
  j["generator"] = m.generator;
  j["fps"] = m.fps;
  j["width"] = m.width;
  j["height"] = m.height;
  j["codec"] = m.codec;
  j["pixel_format"] = m.pixel_format;
  j["renderer"] = m.renderer;
  j["lighting"] = m.lighting;
  if (!m.eyes.empty()) j["eyes"] = m.eyes;
  j["basis"] = m.basis;
  j["motion_blur_subframes"] = m.motion_blur_subframes;
  return j;
}

}  // namespace

std::string StimulusSettingsText(const StimulusManifest& m) {
  return SettingsJson(m).dump();
}

std::string Figure5Item(const StimulusManifest& manifest) {
  const ManifestExpression* best = nullptr;
  auto slower = [](double a, double b) {  // a NaN is slower than any number
    return std::isnan(b) ? false : std::isnan(a) || a > b;
  };
  for (const ManifestExpression& e : manifest.expressions) {
    const auto a = e.weights.find("A"), b = e.weights.find("B");
    if (a == e.weights.end() || b == e.weights.end() || a->second.empty() || b->second.empty())
      continue;
    if (!best || slower(best->head_speed_mm_s, e.head_speed_mm_s)) best = &e;
  }
  return best ? best->name : std::string();
}

void WriteStimulusManifest(const StimulusManifest& m, const std::filesystem::path& path) {
  json j = SettingsJson(m);
  j["expressions"] = json::array();
  for (const auto& x : m.expressions) {
    json e;
    e["name"] = x.name;
    e["frames"] = x.frames;
    e["duration_s"] = x.duration_s;
    e["head_speed_mm_s"] = x.head_speed_mm_s;
    e["mesh_difference_mm"] = x.mesh_difference_mm;
    e["movies"] = x.movies;
    if (!x.reference.empty()) e["reference"] = x.reference;
    if (!x.frozen.empty()) e["frozen"] = x.frozen;
    if (!x.offset.empty()) e["offset"] = x.offset;
    if (!x.anchors.empty()) e["anchors"] = x.anchors;
    for (const auto& [k, a] : x.audio)
      e["audio"][k] = {{"codec", a.codec},       {"rate_hz", a.rate_hz},
                       {"channels", a.channels}, {"duration_s", a.duration_s},
                       {"start_s", a.start_s},   {"loudness_lufs", a.loudness_lufs}};
    if (!x.sha256.empty()) e["sha256"] = x.sha256;
    if (!x.covariates.empty()) e["covariates"] = x.covariates;
    if (!x.condition_covariates.empty()) e["condition_covariates"] = x.condition_covariates;
    // What `facestudy stimuli` adds, written when it is there (an imported set has none).
    if (!x.take.empty()) e["take"] = x.take;
    if (!x.capture_format.empty())
      e["capture"] = {{"format", x.capture_format}, {"mapping", x.capture_mapping}};
    if (!x.gltf.empty()) e["gltf"] = x.gltf;
    if (!x.residual_mm_rms.empty()) e["residual_mm_rms"] = x.residual_mm_rms;
    if (!x.face_coverage_start.empty()) e["face_coverage_start"] = x.face_coverage_start;
    if (!x.take.empty() || x.touches_border) e["face_touches_frame_border"] = x.touches_border;
    if (x.peak_frame_120hz >= 0) e["peak_frame_120hz"] = x.peak_frame_120hz;
    if (!x.weights.empty() || !x.head_pose.empty()) {
      e["weights"] = x.weights;
      e["weights"]["head_pose"] = x.head_pose;
    }
    j["expressions"].push_back(e);
  }
  WriteFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace facestudy::formats
