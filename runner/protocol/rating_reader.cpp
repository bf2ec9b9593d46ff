#include "runner/protocol/rating_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "facestudy/common/input_error.h"
#include "runner/protocol/toml_fields.h"

namespace facestudy::protocol {

namespace {

using fields::Get;
using fields::Line;

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

int KeyLine(const toml::table& t, const char* key) {
  return t.get(key) ? Line(*t.get(key)) : Line(t);
}

std::vector<std::string> Labels(const toml::table& q, const std::string& file) {
  std::vector<std::string> out;
  const toml::node* n = q.get("labels");
  if (!n) return out;
  if (!n->is_array()) throw InputError(file, Line(*n), "labels must be a list of texts");
  for (const auto& x : *n->as_array()) {
    if (!x.is_string()) throw InputError(file, Line(x), "each label must be a text");
    out.push_back(*x.value<std::string>());
    if (out.back().empty() || out.back().size() > 40)
      throw InputError(file, Line(x), "a label must be 1 to 40 characters");
  }
  return out;
}

}  // namespace

bool Scale::Takes(double v) const {
  if (!std::isfinite(v)) return false;
  if (kind == "slider") return v >= min && v <= max;
  return v == std::floor(v) && v >= lowest && v <= lowest + points - 1;
}

Scale AcrScale() {
  return {"categories", 1, 5, {"Bad", "Poor", "Fair", "Good", "Excellent"}};
}

Scale DcrScale() {
  return {"categories",
          1,
          5,
          {"Very annoying", "Annoying", "Slightly annoying", "Perceptible but not annoying",
           "Imperceptible"}};
}

Scale SliderScale() {
  return {"slider", 0, 0, {"Bad", "Excellent"}, 0, 100};
}

Scale ReadScale(const toml::table& q, const std::string& file, const Design& d) {
  for (const char* key : kScaleKeys)
    if (q.get(key) && !d.ratings())
      throw InputError(file, Line(*q.get(key)),
                       std::string(key) +
                           ": a rating scale goes with kind = \"acr\", \"dcr\" or \"mushra\"; "
                           "a pairs or XAB trial is answered by choosing a clip");
  if (!d.ratings()) return {};
  const std::string kind = Get<std::string>(q, file, "scale", d.mushra() ? "slider" : d.kind);
  Scale s;
  if (kind == "acr")
    s = AcrScale();
  else if (kind == "dcr")
    s = DcrScale();
  else if (kind == "slider")
    s = SliderScale();
  else if (kind == "categories")
    s = {"categories", 1, 0, {}};
  else
    throw InputError(file, KeyLine(q, "scale"),
                     "scale = \"" + kind +
                         "\": a scale is \"acr\", \"dcr\", \"slider\" or "
                         "\"categories\" (with points and labels)");
  const std::vector<std::string> labels = Labels(q, file);
  if (s.kind == "slider") {
    s.min = Get<double>(q, file, "min", 0.0);
    s.max = Get<double>(q, file, "max", 100.0);
    if (!std::isfinite(s.min) || !std::isfinite(s.max) || s.min >= s.max)
      throw InputError(file, KeyLine(q, q.get("max") ? "max" : "min"),
                       "a slider's range must run from min to a larger max (it is " +
                           Number(s.min) + " to " + Number(s.max) + ")");
    if (q.get("labels") && labels.size() != 2)
      throw InputError(
          file, KeyLine(q, "labels"),
          "a slider takes two labels, its two ends (" + std::to_string(labels.size()) + " given)");
    if (!labels.empty()) s.labels = labels;
    return s;
  }
  for (const char* key : {"min", "max"})
    if (q.get(key))
      throw InputError(file, Line(*q.get(key)), std::string(key) + " goes with scale = \"slider\"");
  s.lowest = Get<int>(q, file, "lowest", s.lowest);
  s.points =
      Get<int>(q, file, "points", q.get("labels") ? static_cast<int>(labels.size()) : s.points);
  if (s.points < 2 || s.points > kMaxScalePoints)
    throw InputError(file, KeyLine(q, q.get("points") ? "points" : "labels"),
                     "a scale of " + std::to_string(s.points) +
                         (s.points == 1 ? " point" : " points") + ": a rating scale has 2 to " +
                         std::to_string(kMaxScalePoints));
  if (q.get("labels")) s.labels = labels;
  if (static_cast<int>(s.labels.size()) != s.points)
    throw InputError(file, KeyLine(q, q.get("labels") ? "labels" : "points"),
                     std::to_string(s.labels.size()) + " labels for " + std::to_string(s.points) +
                         " points: each point needs its label, the lowest first");
  return s;
}

void ReadAnchors(const toml::table& t, const std::string& file, Design& d) {
  const toml::node* n = t.get("anchors");
  if (n && !d.mushra())
    throw InputError(file, Line(*n),
                     "anchors go with kind = \"mushra\" (hidden among its clips); an ACR or "
                     "DCR design rates the set's own clips");
  for (const Question& q : d.questions)
    if (d.mushra() && q.scale.kind != "slider")
      throw InputError(file, q.line,
                       "a MUSHRA trial rates each of its clips on a slider: scale = \"slider\" "
                       "(the default), not \"" +
                           q.scale.kind + "\"");
  if (!d.mushra()) return;
  if (!n) {
    d.anchors = {kAnchorKinds[0]};
    return;
  }
  if (!n->is_array()) throw InputError(file, Line(*n), "anchors must be a list of anchor kinds");
  for (const auto& x : *n->as_array()) {
    const std::optional<std::string> kind = x.value<std::string>();
    bool known = false;
    for (const char* k : kAnchorKinds) known |= kind && *kind == k;
    if (!known)
      throw InputError(file, Line(x),
                       "an anchor is \"quarter_resolution\" (the reference at a quarter of its "
                       "width and height, scaled back up) or \"frame_drop\" (three frames in four "
                       "dropped, each kept one held four times)" +
                           (kind ? ", not \"" + *kind + "\"" : std::string()));
    if (std::find(d.anchors.begin(), d.anchors.end(), *kind) != d.anchors.end())
      throw InputError(file, Line(x), "the anchor \"" + *kind + "\" is listed twice");
    d.anchors.push_back(*kind);
  }
}

Question DefaultRatingQuestion(const Design& d) {
  if (d.mushra())
    return {"quality", "How good is each clip, against the reference?", d.line, SliderScale()};
  if (d.kind == "dcr")
    return {"quality", "How annoying is the impairment of the second clip against the first?",
            d.line, DcrScale()};
  return {"quality", "How good is this clip?", d.line, AcrScale()};
}

void RequireChoiceDesign(const Protocol& p, const std::string& command) {
  if (!p.design.ratings()) return;
  throw InputError(p.file.string(), p.design.line,
                   "kind = \"" + p.design.kind + "\": " + command +
                       " drives the window with choices only in this version: simulate raters "
                       "without --visual (data-only)");
}

void RequireWindowDesign(const Protocol& p) {
  if (!p.design.ratings()) return;
  if (p.design.kind != "acr")
    throw InputError(p.file.string(), p.design.line,
                     "kind = \"" + p.design.kind +
                         "\": the lab window (facestudy run) rates acr trials; dcr and mushra "
                         "trials run in participants' browsers in this version (facestudy serve)");
  if (p.design.Asked().size() > static_cast<size_t>(kMaxWindowRatingQuestions))
    throw InputError(p.file.string(), p.design.line,
                     "the lab window shows at most " + std::to_string(kMaxWindowRatingQuestions) +
                         " rating questions on one screen; this design asks " +
                         std::to_string(p.design.Asked().size()));
}

}  // namespace facestudy::protocol
