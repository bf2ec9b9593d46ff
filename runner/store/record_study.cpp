#include "runner/store/record_study.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"

namespace facestudy::store {

namespace fs = std::filesystem;

void CheckStudyProtocol(const StudyStore& s, const protocol::Protocol& p) {
  // One study, one protocol: another protocol's participants would mix two schedules.
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"name", p.name}, {"seed", std::to_string(p.seed)}})
    if (const std::string old = s.StudyValue(key); !old.empty() && old != value)
      throw InputError(s.path(), 0,
                       "holds the study with " + key + " " + old + ", and " + p.file.string() +
                           " has " + key + " " + value +
                           ": use the study's own protocol, or a new " + OptionField("study") +
                           " folder");
}

void RecordStudy(StudyStore& s, const protocol::Protocol& p) {
  CheckStudyProtocol(s, p);
  s.SetStudyValue("name", p.name);
  s.SetStudyValue("stimuli", fs::absolute(p.stimuli).string());
  s.SetStudyValue("protocol", fs::absolute(p.file).string());
  s.SetStudyValue("seed", std::to_string(p.seed));  // the schedules'
  RecordDesign(s, p);
}

void RecordDesign(StudyStore& s, const protocol::Protocol& p) {
  formats::BehDesign d;
  d.kind = p.design.kind, d.pairs = p.design.pairs, d.reference = p.design.reference;
  if (!p.condition_pairs.empty()) {
    d.condition_pairs = p.condition_pairs, d.conditions.clear();
    for (const auto& [a, b] : p.condition_pairs)
      for (const std::string& c : {a, b})
        if (std::find(d.conditions.begin(), d.conditions.end(), c) == d.conditions.end())
          d.conditions.push_back(c);
  }
  for (const protocol::Question& q : p.design.questions) d.questions.push_back({q.id, q.prompt});
  s.SetStudyValue("design", formats::DesignJson(d));
  s.SetStudyValue("analysis", study::AnalysisPlanJson(p.analysis));
  nlohmann::json items = nlohmann::json::array();
  for (const protocol::QuestionnaireItem& q : p.questionnaire) {
    nlohmann::json item = {
        {"id", q.id}, {"prompt", q.prompt}, {"type", q.type}, {"options", q.options}};
    // Only what the protocol declares: an item of the paper's kind is recorded as before.
    if (!q.unit.empty()) item["unit"] = q.unit;
    if (std::isfinite(q.minimum)) item["minimum"] = q.minimum;
    if (std::isfinite(q.maximum)) item["maximum"] = q.maximum;
    if (!q.labels.empty()) item["labels"] = q.labels;
    items.push_back(item);
  }
  s.SetStudyValue("questionnaire", items.dump());
}

std::optional<formats::BehDesign> RecordedDesign(const StudyStore& s) {
  const std::string v = s.StudyValue("design");
  if (v.empty()) return std::nullopt;
  return formats::ParseDesignJson(v, s.path());
}

std::vector<protocol::QuestionnaireItem> RecordedQuestionnaire(const StudyStore& s) {
  const std::string v = s.StudyValue("questionnaire");
  if (v.empty()) return {};
  const nlohmann::json j = nlohmann::json::parse(v, nullptr, /*allow_exceptions=*/false);
  if (!j.is_array())
    throw InputError(s.path(), 0, "the recorded questionnaire is not a JSON array");
  std::vector<protocol::QuestionnaireItem> out;
  try {
    for (const auto& item : j) {
      protocol::QuestionnaireItem q{
          item.at("id").get<std::string>(), item.at("prompt").get<std::string>(),
          item.at("type").get<std::string>(), item.at("options").get<std::vector<std::string>>()};
      // A store of an earlier facestudy has none of these: the item's defaults.
      if (item.contains("unit")) q.unit = item.at("unit").get<std::string>();
      if (item.contains("minimum")) q.minimum = item.at("minimum").get<double>();
      if (item.contains("maximum")) q.maximum = item.at("maximum").get<double>();
      if (item.contains("labels")) q.labels = item.at("labels").get<std::vector<std::string>>();
      // What the protocol reader refuses, refused here too: a store edited by hand.
      const double lo = q.Minimum(), hi = q.Maximum();
      const bool scale_ok = q.type != "scale" || (lo == std::floor(lo) && hi == std::floor(hi) &&
                                                  hi - lo + 1 <= formats::kMaxScalePoints);
      if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi) || !scale_ok)
        throw InputError(s.path(), 0,
                         "the recorded questionnaire is damaged: item '" + q.id +
                             "' has the range " + std::to_string(lo) + " to " + std::to_string(hi));
      out.push_back(q);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(s.path(), 0,
                     std::string("the recorded questionnaire is damaged: ") + e.what());
  }
  return out;
}

study::AnalysisPlan RecordedAnalysisPlan(const StudyStore& s) {
  const std::string v = s.StudyValue("analysis");
  study::AnalysisPlan plan =
      v.empty() ? study::AnalysisPlan{} : study::ParseAnalysisPlan(v, s.path());
  plan.questionnaire = RecordedQuestionnaire(s);
  if (const auto design = RecordedDesign(s))
    plan.questions = design->questions, plan.kind = design->kind;
  if (plan.study_name.empty()) plan.study_name = s.StudyValue("name");
  return plan;
}

}  // namespace facestudy::store
