#include "runner/protocol/protocol.h"

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>

#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "facestudy/common/regular_file.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "runner/input/keys.h"
#include "runner/protocol/analysis_reader.h"
#include "runner/protocol/audio_reader.h"
#include "runner/protocol/catch_reader.h"
#include "runner/protocol/design.h"
#include "runner/protocol/exclusion_reader.h"
#include "runner/protocol/online_reader.h"
#include "runner/protocol/questionnaire_reader.h"
#include "runner/protocol/toml_fields.h"

namespace facestudy::protocol {

namespace fs = std::filesystem;

namespace {

using fields::Get;
using fields::Line;
using fields::OnlyKeys;
using fields::Table;

constexpr int kMaxBlocks = 1000;  // 1000 blocks of 12 pairs: 12,000 trials
constexpr int kMaxRateHz = 1000;  // refresh and movie rates

// [study]: name, stimuli (relative to the protocol file), blocks (even), seed.
void ReadStudy(const toml::table& root, const std::string& file, const fs::path& path,
               Protocol& p) {
  const toml::table& study = Table(root, file, "study", true);
  OnlyKeys(study, file, "[study]", {"name", "stimuli", "blocks", "seed"});
  p.name = Get<std::string>(study, file, "name", "", true);
  CheckId(p.name, "study name", file, Line(*study.get("name")));
  p.stimuli = path.parent_path() / Get<std::string>(study, file, "stimuli", "../results/stimuli");
  p.blocks = Get<int>(study, file, "blocks", 1, true);
  p.seed = Get<long long>(study, file, "seed", 1);
  if (p.seed < 0)
    throw InputError(file, Line(*study.get("seed")),
                     "seed " + std::to_string(p.seed) + " is negative: it must be 0 to 2^63-1");
  if (p.blocks < 1 || p.blocks > kMaxBlocks)
    throw InputError(file, Line(*study.get("blocks")),
                     "blocks must be 1 to " + std::to_string(kMaxBlocks));
}

// A design that shows pairs side by side needs an even block count; a rating design,
// whose clips have no side, takes any.
void CheckBlocksEven(const toml::table& root, const std::string& file, const Protocol& p) {
  if (p.blocks % 2 == 0 || p.design.ratings()) return;
  throw InputError(file, Line(*Table(root, file, "study", true).get("blocks")),
                   "pairs cannot be counterbalanced over " + std::to_string(p.blocks) +
                       " blocks: each pair must show each of its conditions on the left in "
                       "exactly half of them; the smallest block count that can is " +
                       std::to_string(p.blocks + 1) + " (use an even number)");
}

// [pairs]: from_manifest, or the expressions by name. A protocol with a [design] and no
// [pairs] takes every item of the set (the design says which conditions).
void ReadPairs(const toml::table& root, const std::string& file, Protocol& p) {
  if (!root.get("pairs") && root.get("design")) {
    p.pairs_from_manifest = true;
    return;
  }
  const toml::table& pairs = Table(root, file, "pairs", true);
  OnlyKeys(pairs, file, "[pairs]", {"from_manifest", "expressions"});
  p.pairs_from_manifest = Get<bool>(pairs, file, "from_manifest", false);
  if (const toml::node* e = pairs.get("expressions")) {
    if (!e->is_array()) throw InputError(file, Line(*e), "expressions must be an array of names");
    if (p.pairs_from_manifest)
      throw InputError(file, Line(*e),
                       "expressions and from_manifest = true exclude each other: list the "
                       "expressions, or take every one of the manifest");
    for (const auto& x : *e->as_array()) {
      if (!x.is_string()) throw InputError(file, Line(x), "expressions must be strings");
      const std::string name = *x.value<std::string>();
      CheckLabel(name, "expression name", file, Line(x));
      if (std::find(p.expressions.begin(), p.expressions.end(), name) != p.expressions.end())
        throw InputError(file, Line(x),
                         "expression '" + name +
                             "' is listed twice: each pair is shown once a "
                             "block");
      p.expressions.push_back(name);
    }
  }
  if (!p.pairs_from_manifest && p.expressions.empty())
    throw InputError(file, Line(pairs), "no pairs: set from_manifest = true or list expressions");
}

// [keys]: left and right, key names (runner/input/keys.h), not the same.
void ReadKeys(const toml::table& root, const std::string& file, Protocol& p) {
  const toml::table& keys = Table(root, file, "keys", false);
  OnlyKeys(keys, file, "[keys]", {"left", "right"});
  p.key_left = Get<std::string>(keys, file, "left", "LEFT");
  p.key_right = Get<std::string>(keys, file, "right", "RIGHT");
  for (const auto& [name, value] : {std::pair{"left", p.key_left}, std::pair{"right", p.key_right}})
    if (!input::IsKeyName(value))
      throw InputError(file, keys.get(name) ? Line(*keys.get(name)) : 0,
                       std::string(name) + " = \"" + value +
                           "\" is not a key name (LEFT, RIGHT, UP, DOWN, SPACE, A-Z, 0-9)");
  if (p.key_left == p.key_right)
    throw InputError(file, keys.get("right") ? Line(*keys.get("right")) : 0,
                     "left and right are both " + p.key_left + ": every answer would be one side");
}

// [display]: refresh rate (a multiple of the movie rate), full screen, background, size.
void ReadDisplay(const toml::table& root, const std::string& file, Protocol& p) {
  const toml::table& display = Table(root, file, "display", false);
  OnlyKeys(display, file, "[display]",
           {"refresh_hz", "movie_fps", "fullscreen", "background", "pair_width_deg",
            "viewing_distance_cm", "monitor_width_mm", "photodiode"});
  p.refresh_hz = Get<int>(display, file, "refresh_hz", 60);
  p.photodiode = Get<bool>(display, file, "photodiode", false);
  p.movie_fps = Get<int>(display, file, "movie_fps", 30);
  p.fullscreen = Get<bool>(display, file, "fullscreen", false);
  p.pair_width_deg = Get<double>(display, file, "pair_width_deg", 0.0);
  p.viewing_distance_cm = Get<double>(display, file, "viewing_distance_cm", 0.0);
  p.monitor_width_mm = Get<double>(display, file, "monitor_width_mm", 0.0);
  for (const char* k : {"pair_width_deg", "viewing_distance_cm", "monitor_width_mm"})
    if (const toml::node* n = display.get(k)) {
      const double v = n->value<double>().value_or(0);
      if (!std::isfinite(v)) throw InputError(file, Line(*n), std::string(k) + " must be finite");
      if (v < 0) throw InputError(file, Line(*n), std::string(k) + " must not be negative");
    }
  if (const toml::node* n = display.get("monitor_width_mm"); n && !(p.monitor_width_mm > 0))
    throw InputError(file, Line(*n),
                     "monitor_width_mm must be positive (leave it out to take the width the "
                     "display reports)");
  if (p.pair_width_deg >= 180)
    throw InputError(file, Line(*display.get("pair_width_deg")),
                     "pair_width_deg must be under 180 degrees");
  if ((p.pair_width_deg > 0) != (p.viewing_distance_cm > 0))
    throw InputError(file, Line(display),
                     "pair_width_deg and viewing_distance_cm go together: give both or neither");
  if (p.refresh_hz > kMaxRateHz || p.movie_fps > kMaxRateHz)
    throw InputError(file, Line(display),
                     "refresh_hz and movie_fps must be at most " + std::to_string(kMaxRateHz));
  for (const auto& [key, v] :
       {std::pair<const char*, int>{"refresh_hz", p.refresh_hz}, {"movie_fps", p.movie_fps}})
    if (v <= 0)
      throw InputError(file, display.get(key) ? Line(*display.get(key)) : Line(display),
                       std::string(key) + " must be positive (it is " + std::to_string(v) + ")");
  if (p.refresh_hz % p.movie_fps != 0)
    throw InputError(file,
                     display.get("refresh_hz") ? Line(*display.get("refresh_hz")) : Line(display),
                     "refresh_hz " + std::to_string(p.refresh_hz) +
                         " is not an integer multiple of movie_fps " + std::to_string(p.movie_fps));
  if (const toml::node* bg = display.get("background")) {
    const toml::array* a = bg->as_array();
    if (!a || a->size() != 3)
      throw InputError(file, Line(*bg), "background must be [r, g, b] in 0..1");
    for (size_t i = 0; i < 3; ++i) {
      auto v = (*a)[i].value<double>();
      if (!v || *v < 0 || *v > 1)
        throw InputError(file, Line(*bg), "background must be [r, g, b] in 0..1");
      p.background[i] = *v;
    }
  }
}

// [timing] and [instructions].
void ReadTimingAndInstructions(const toml::table& root, const std::string& file, Protocol& p) {
  const toml::table& timing = Table(root, file, "timing", false);
  OnlyKeys(timing, file, "[timing]", {"policy", "repeat_dropped_trials"});
  p.timing_policy = Get<std::string>(timing, file, "policy", "paced-ok");
  if (p.timing_policy != "vsync" && p.timing_policy != "paced-ok")
    throw InputError(file, Line(*timing.get("policy")), "policy must be \"vsync\" or \"paced-ok\"");
  p.repeat_dropped_trials = Get<bool>(timing, file, "repeat_dropped_trials", false);
  const toml::table& ins = Table(root, file, "instructions", false);
  OnlyKeys(ins, file, "[instructions]", {"start", "block_break", "end"});
  p.instructions_start = Get<std::string>(ins, file, "start", "");
  p.instructions_block_break = Get<std::string>(ins, file, "block_break", "");
  p.instructions_end = Get<std::string>(ins, file, "end", "");
}

// A name kept to letters, digits, '-' and '_' (any other byte '_'), for a file name.
std::string FileNamePart(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
          c == '_'))
      c = '_';
  return out;
}

// The one trial of a MUSHRA design's item `e` (its movies checked but the anchors', which
// runner/catch_movies makes): the labelled reference, then hidden every rated condition,
// the reference and the anchors (protocol.h, Pair::hidden).
Pair MushraPair(const Protocol& p, const formats::ManifestExpression& e) {
  const std::string& ref = p.design.reference;
  Pair pair{e.name, e.Movie(ref), "", ref, ref, ""};
  for (const auto& c : p.condition_pairs) pair.hidden.push_back({c.first, e.Movie(c.first)});
  pair.hidden.push_back({ref, e.Movie(ref)});
  for (const auto& movie : pair.movies())
    if (!fs::exists(p.stimuli / movie))
      throw InputError((p.stimuli / movie).string(), 0, "movie of '" + e.name + "' is missing");
  for (const std::string& kind : p.design.anchors) {
    if (e.movies.count(AnchorCondition(kind)))
      throw InputError(p.file.string(), p.design.line,
                       "the set has a condition named '" + AnchorCondition(kind) +
                           "', the name of the anchor facestudy makes: rename it");
    pair.hidden.push_back({AnchorCondition(kind), AnchorMoviePath(e.name, ref, kind)});
  }
  if (static_cast<int>(pair.hidden.size()) > kMaxHiddenClips)
    throw InputError(p.file.string(), p.design.line,
                     "a MUSHRA trial of " + std::to_string(pair.hidden.size()) +
                         " hidden clips (conditions, the reference and the anchors): it shows " +
                         std::to_string(kMaxHiddenClips) + " at most");
  return pair;
}

// With [catch]: one catch pair per item of `names` (protocol.h, Protocol::catch_pairs),
// of the design's first condition; the movies it is made from exist (ResolvePairs
// checked them), a frozen copy need not yet. More catch trials a block than trials of
// the design are refused at the [catch] line.
void ResolveCatchPairs(Protocol& p, const formats::StimulusManifest& m,
                       const std::vector<std::string>& names) {
  p.catch_pairs.clear();
  if (!p.catch_trials.any() || p.condition_pairs.empty()) return;
  if (static_cast<size_t>(p.catch_trials.per_block) > p.pairs.size())
    throw InputError(p.file.string(), p.catch_trials.line,
                     "per_block = " + std::to_string(p.catch_trials.per_block) +
                         " catch trials need as many trials of the design in every block (none "
                         "comes first, none follows another), and a block here has " +
                         std::to_string(p.pairs.size()) + ": use per_block = 1 to " +
                         std::to_string(p.pairs.size()));
  const std::string& condition = p.condition_pairs.front().first;
  for (const std::string& n : names) {
    const formats::ManifestExpression* e = m.Find(n);
    const std::string clip = e->Movie(condition);
    if (p.catch_trials.kind == kFrozenCondition)
      p.catch_pairs.push_back(
          {n, clip, FrozenMoviePath(n, condition), condition, kFrozenCondition, {}});
    else if (p.catch_trials.kind == kOffsetCondition)
      p.catch_pairs.push_back(
          {n, clip, OffsetMoviePath(n, condition), condition, kOffsetCondition, {}});
    else
      p.catch_pairs.push_back(
          {n, e->reference, clip, kIdenticalCondition, condition, e->reference});
  }
}

}  // namespace

std::string FrozenMoviePath(const std::string& item, const std::string& condition) {
  return "catch/" + FileNamePart(item) + "_" + FileNamePart(condition) + "_frozen.mp4";
}

std::string OffsetMoviePath(const std::string& item, const std::string& condition) {
  return "catch/" + FileNamePart(item) + "_" + FileNamePart(condition) + "_offset" +
         std::to_string(kCatchOffsetMs) + ".mp4";
}

std::string AnchorMoviePath(const std::string& item, const std::string& reference,
                            const std::string& kind) {
  return "anchors/" + FileNamePart(item) + "_" + FileNamePart(reference) + "_" +
         FileNamePart(kind) + ".mp4";
}

std::string AnchorCondition(const std::string& kind) {
  return "anchor_" + kind;
}

Protocol ReadProtocol(const fs::path& path) {
  const std::string file = path.string();
  RequireRegularFile(path);
  const toml::table root = fields::ParseFile(file);
  Protocol p;
  p.file = path;
  OnlyKeys(root, file, "the protocol",
           {"study", "pairs", "design", "keys", "display", "timing", "instructions",
            "questionnaire", "online", "analysis", "exclusion", "catch", "audio"});
  ReadStudy(root, file, path, p);
  ReadPairs(root, file, p);
  ReadDesign(root, file, p);
  CheckBlocksEven(root, file, p);
  ReadCatch(root, file, p);  // after the design, whose kind it takes; before [exclusion]
  ReadAudio(root, file, p);  // after the design: "reference" needs an XAB design
  if (p.catch_trials.kind == kOffsetCondition && !p.audio.plays())
    throw InputError(file, p.catch_trials.line,
                     "[catch] kind = \"offset\" shows a clip out of sync with its sound, and "
                     "this protocol plays none: add [audio] play = \"left\" (or \"right\")");
  ReadKeys(root, file, p);
  ReadDisplay(root, file, p);
  ReadTimingAndInstructions(root, file, p);
  ReadQuestionnaire(root, file, p);
  ReadOnline(root, file, p);
  ReadAnalysis(root, file, p);  // after the questionnaire, which its correlations name
  // [exclusion] after ReadAnalysis, which sets p.analysis.
  ReadExclusion(root, file, p);
  return p;
}

void ResolvePairs(Protocol& p, const fs::path& stimuli) {
  if (!stimuli.empty()) p.stimuli = stimuli;
  const fs::path manifest = p.stimuli / "manifest.json";
  if (!fs::exists(manifest))
    throw InputError(manifest.string(), 0,
                     "cannot be opened (build a stimulus set with facestudy stimuli)");
  const formats::StimulusManifest m = formats::ReadStimulusManifest(manifest);
  if (m.fps != p.movie_fps)
    throw InputError(manifest.string(), 0,
                     "its movies are " + std::to_string(m.fps) + " fps, and " + p.file.string() +
                         " has movie_fps = " + std::to_string(p.movie_fps) +
                         ": every movie frame would be held for the wrong number of refreshes",
                     "fps");
  std::vector<std::string> names = p.expressions;
  if (p.pairs_from_manifest)
    for (const auto& e : m.expressions) names.push_back(e.name);
  p.condition_pairs = ConditionPairs(p, m, manifest.string());
  CheckAnalysisAgainstSet(p, m, manifest.string());
  p.pairs.clear();
  for (const auto& n : names) {
    const formats::ManifestExpression* found = m.Find(n);
    if (!found)
      throw InputError(manifest.string(), 0,
                       "has no expression '" + n + "' that " + p.file.string() + " asks for");
    if (p.design.xab() && found->reference.empty())
      throw InputError(manifest.string(), 0,
                       "item '" + n + "' has no reference clip, and " + p.file.string() +
                           " asks for an XAB design (kind = \"xab\"), which shows every "
                           "item's reference: import the set with a reference column");
    if (p.design.mushra()) {
      p.pairs.push_back(MushraPair(p, *found));
      continue;
    }
    for (const auto& [a, b] : p.condition_pairs) {
      Pair pair{n,
                found->Movie(a),
                b.empty() ? std::string() : found->Movie(b),  // ACR: one clip
                a,
                b,
                p.design.xab() ? found->reference : std::string()};
      for (const auto& movie : pair.movies())
        if (!fs::exists(p.stimuli / movie))
          throw InputError((p.stimuli / movie).string(), 0, "movie of '" + n + "' is missing");
      p.pairs.push_back(pair);
    }
  }
  ResolveCatchPairs(p, m, names);
}

}  // namespace facestudy::protocol
