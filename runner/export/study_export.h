#pragma once
// Exports of a study's database: trials.csv (participant,expression,block,trial,a_side,
// response,chose_a,rt_s; trial counts from 1 in presentation order), participants.csv,
// preference_scores.csv (participant x expression) and BIDS-style
// sub-<id>/beh/sub-<id>_task-<study>_beh.tsv with a JSON sidecar describing every column.
// The same tables feed `facestudy analyze --study`.

#include <filesystem>

#include "analysis/study/study_tables.h"
#include "runner/store/study_store.h"

namespace facestudy::exporting {

// The analysis tables of a study (metrics from the stimulus manifest the study used).
study::StudyTables StudyTablesFrom(const store::StudyStore& store);

// Writes the exports into `out`; returns the number of files written.
int ExportStudy(const store::StudyStore& store, const std::filesystem::path& out);

}  // namespace facestudy::exporting
