#include "runner/web/page_json.h"

#include <nlohmann/json.hpp>

namespace facestudy::web {

using nlohmann::json;

namespace {

// A questionnaire item as the page renders it (screens.js): id, prompt, type, options (the
// answers it takes: choice options, scale points), choices [{value, text}] (text: what
// the screen shows, a scale's point with its label); a number's and a scale's minimum and
// maximum, a number's unit ("" for none) and range (its declared range and unit in words,
// as the lab window shows them: "18 to 99 years"; "" where it declares neither).
json QuestionnaireItemJson(const protocol::QuestionnaireItem& item) {
  json choices = json::array();
  const std::vector<std::string> values = item.choices();
  for (size_t i = 0; i < values.size(); ++i)
    choices.push_back({{"value", values[i]}, {"text", item.ChoiceText(i)}});
  json j = {{"id", item.id},
            {"prompt", item.prompt},
            {"type", item.type},
            {"options", values},
            {"choices", choices},
            {"unit", item.unit},
            {"range", item.RangeText()}};
  if (item.numeric()) j["minimum"] = item.Minimum(), j["maximum"] = item.Maximum();
  return j;
}

}  // namespace

// What the page needs of the protocol: keys, rates, colours, questionnaire, the design's
// kind, layout, trial question (the first question's prompt) and questions [{id, prompt}]
// in the order they are asked, [online], and for a protocol whose trials play sound
// audio {play, volume_db, headphone_check} (absent otherwise: the page plays none); the
// texts come with the steps.
nlohmann::json ProtocolJson(const protocol::Protocol& p) {
  json q = json::array();
  for (const auto& item : p.questionnaire) q.push_back(QuestionnaireItemJson(item));
  json questions = json::array();
  for (const auto& x : p.design.Asked()) {
    questions.push_back({{"id", x.id}, {"prompt", x.prompt}});
    if (x.scale.rating())
      questions.back()["scale"] = {{"kind", x.scale.kind},     {"lowest", x.scale.lowest},
                                   {"points", x.scale.points}, {"labels", x.scale.labels},
                                   {"min", x.scale.min},       {"max", x.scale.max}};
  }
  json j = {{"name", p.name},
            {"key_left", p.key_left},
            {"key_right", p.key_right},
            {"refresh_hz", p.refresh_hz},
            {"movie_fps", p.movie_fps},
            {"background", {p.background[0], p.background[1], p.background[2]}},
            {"fullscreen", p.fullscreen},
            {"photodiode", p.photodiode},
            {"pair_width_deg", p.pair_width_deg},
            {"viewing_distance_cm", p.viewing_distance_cm},
            {"questionnaire", q},
            {"design",
             {{"kind", p.design.kind},
              {"layout", p.design.layout},
              {"question", p.design.question},
              {"questions", questions},
              {"play_through", p.design.play_through}}},
            {"repeat_focus_lost", p.online.repeat_focus_lost},
            {"card_calibration", p.online.card_calibration},
            {"virtual_chinrest", p.online.virtual_chinrest}};
  if (p.audio.plays())
    j["audio"] = {{"play", protocol::SoundClipName(p.audio.play)},
                  {"volume_db", p.audio.volume_db},
                  {"headphone_check", p.audio.headphone_check}};
  return j;
}

// What a step is on the page: {kind, text, trial}; for a break {..., then}, the step after
// it (the session core's StepAfterBreak); for a trial {..., pause}, its pause (PauseOf),
// which names the step Escape again goes to {..., stop} (StepAfterPause; another key
// shows the trial again): the page makes up no step.
nlohmann::json StepJson(const session::Step& s) {
  json j = {{"kind", session::StepName(s.kind)}, {"text", s.text}, {"trial", s.trial}};
  if (s.kind == session::StepKind::kBlockBreak) j["then"] = StepJson(session::StepAfterBreak(s));
  if (s.kind == session::StepKind::kTrial) j["pause"] = StepJson(session::PauseOf(s));
  if (s.kind == session::StepKind::kPause) j["stop"] = StepJson(session::StepAfterPause(s, true));
  return j;
}

}  // namespace facestudy::web
