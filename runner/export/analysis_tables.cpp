#include "runner/export/analysis_tables.h"

#include <cmath>

#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "runner/export/study_export.h"
#include "runner/protocol/protocol.h"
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

}  // namespace facestudy::exporting
