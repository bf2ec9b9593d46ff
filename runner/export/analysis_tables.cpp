#include "runner/export/analysis_tables.h"

#include <algorithm>
#include <cmath>

#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "runner/export/study_export.h"
#include "runner/protocol/protocol.h"
#include "runner/store/record_study.h"
#include "runner/store/study_folder.h"

namespace facestudy::exporting {

namespace fs = std::filesystem;

namespace {

// The manifest of the stimulus set `store` used; empty when it names none.
fs::path StudyManifest(const store::StudyStore& store) {
  const std::string stimuli = store.StudyValue("stimuli");
  return stimuli.empty() ? fs::path() : fs::path(stimuli) / "manifest.json";
}

}  // namespace

void AddStimulusSet(study::StudyTables& t, const fs::path& manifest) {
  if (manifest.empty() || !fs::exists(manifest)) return;
  const formats::StimulusManifest m = formats::ReadStimulusManifest(manifest);
  const std::string item =
      t.plan.figure5_item.empty() ? formats::Figure5Item(m) : t.plan.figure5_item;
  if (!item.empty()) t.figure5 = study::ReadWeightCourses(manifest, item);
  t.covariates = formats::ReadCovariates(manifest);
  if (t.conditions.empty()) t.conditions = m.conditions;
}

study::StudyTables AnalysisTables(const store::StudyStore& store) {
  study::StudyTables t = StudyTablesFrom(store);
  AddStimulusSet(t, StudyManifest(store));
  return t;
}

study::StudyTables AnalysisTables(const AnalysisInputs& in) {
  if (in.trials.empty() && in.study.empty())
    throw InputError(
        "analyze", 0,
        "needs " + OptionField("trials") + " FILE (or " + OptionField("study") + " DIR)");
  study::StudyTables t;
  fs::path manifest;
  if (!in.study.empty()) {
    const auto s = store::OpenStudyForReading(in.study);
    t = StudyTablesFrom(*s);
    if (t.trials.empty()) throw InputError(in.study, 0, "has no recorded trials yet");
    manifest = StudyManifest(*s);
  } else {
    t.trials = formats::ReadTrials(in.trials);
  }
  if (!in.protocol.empty()) {  // the plan it declares, over the one a study recorded
    t.plan = protocol::ReadProtocol(in.protocol).analysis;
    if (!in.study.empty())
      t.notes.push_back("The analysis plan is " + in.protocol.string() +
                        "'s, not the one the study recorded.");
  }
  if (!in.participants.empty()) {
    t.participants = formats::ReadParticipants(in.participants);
    formats::CheckParticipantAnswers(t.participants, t.plan.questionnaire,
                                     in.participants.string());
  }
  if (!in.metrics.empty()) t.metrics = formats::ReadMetrics(in.metrics);
  if (manifest.empty() && in.metrics.extension() == ".json") manifest = in.metrics;
  AddStimulusSet(t, manifest);
  return t;
}

study::RatingsTable RatingsTableOf(const fs::path& study) {
  const auto store = store::OpenStudyForReading(study);
  study::RatingsTable t;
  t.file = store->path();
  auto once = [](std::vector<std::string>& list, const std::string& name) {
    if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
  };
  if (const auto d = store::RecordedDesign(*store); d && (d->kind == "mushra" || d->kind == "dcr"))
    t.reference = d->reference;
  for (const study::ExclusionRule& r : store::RecordedAnalysisPlan(*store).exclusions)
    if (r.name == study::kBt500Rule || r.name == study::kMushraRule) t.rules.push_back(r);
  for (const store::TrialRecord& r : store->Trials())
    for (const store::RatingRecord& x : r.ratings) {  // a MUSHRA clip's its own condition
      const std::string& condition = x.position > 0 ? x.condition : r.condition_a;
      t.ratings.push_back(
          {r.participant, r.expression, condition, x.question, x.value, 0, r.block});
      once(t.questions, x.question);
      once(t.conditions, condition);
    }
  const auto ref = std::find(t.conditions.begin(), t.conditions.end(), t.reference);
  if (ref != t.conditions.end())
    std::rotate(t.conditions.begin(), ref, ref + 1);  // the model's base
  else
    t.reference.clear();  // a DCR study's: shown before each clip, never rated itself
  return t;
}

}  // namespace facestudy::exporting
