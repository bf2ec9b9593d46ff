#pragma once
// What a study was run with, kept in its store by every writer (run, simulate, serve).

#include <optional>
#include <vector>

#include "facestudy/formats/bids_beh.h"
#include "runner/protocol/protocol.h"
#include "runner/store/study_store.h"

namespace facestudy::store {

// Checks, writing nothing, that the store may take the protocol's participants: a study
// holds one protocol, and another study name or seed is refused with InputError(store
// path). A store opened for reading will do.
void CheckStudyProtocol(const StudyStore& store, const protocol::Protocol& p);

// CheckStudyProtocol, then records the protocol's study name, its stimulus set and
// protocol file (absolute paths), the schedules' seed, and RecordDesign's values.
void RecordStudy(StudyStore& store, const protocol::Protocol& p);

// Records what the export describes: the design (key "design", formats::DesignJson of
// the protocol's [design] and its resolved condition pairs), the analysis plan (key
// "analysis": study::AnalysisPlanJson of the protocol's [analysis] and [exclusion]) and
// the questionnaire (key "questionnaire": a JSON array of {id, prompt, type, options},
// with unit, minimum, maximum and labels where the item declares them).
void RecordDesign(StudyStore& store, const protocol::Protocol& p);

// The recorded design; nullopt for a study recorded before designs were kept. Throws
// InputError(store path) for a value that is not a design.
std::optional<formats::BehDesign> RecordedDesign(const StudyStore& store);
// The recorded questionnaire; empty for a study recorded before it was kept; an item
// recorded without unit, minimum, maximum or labels has the item's defaults. Throws
// InputError(store path) for a value that is not one.
std::vector<protocol::QuestionnaireItem> RecordedQuestionnaire(const StudyStore& store);
// The recorded analysis plan with the recorded questionnaire; the default plan (declared
// false) for a study recorded before plans were kept. Throws InputError(store path) for a
// value that is not one.
study::AnalysisPlan RecordedAnalysisPlan(const StudyStore& store);

}  // namespace facestudy::store
