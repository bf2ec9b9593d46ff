#pragma once
// Exports of a study's database, as a BIDS dataset (BIDS 1.9.0, which `bids-validator`
// 1.15 passes):
//   dataset_description.json, README, participants.tsv and participants.json
//       (facestudy/formats/bids_dataset.h)
//   sub-<id>/beh/sub-<id>_task-<study>_beh.tsv and .json: every trial shown, with the
//       pair's conditions, the design, focus losses and each session's environment
//       (facestudy/formats/bids_beh.h)
//   derivatives/facestudy/: dataset_description.json (a derivative), trials.csv
//       (participant,expression,block,trial,a_side,response,chose_a,rt_s and the
//       conditions; the valid trials, counted from 1 in presentation order),
//       participants.csv and preference_scores.csv (participant x expression)
//       (facestudy/formats/study_tables.h)
// The same tables feed `facestudy analyze --study`.

#include <filesystem>
#include <string>

#include "analysis/study/study_tables.h"
#include "runner/store/study_store.h"

namespace facestudy::exporting {

// Where an export keeps the derived tables, relative to its folder.
inline constexpr const char* kDerivativesFolder = "derivatives/facestudy";

// The analysis tables of a study (metrics from the stimulus manifest the study used).
study::StudyTables StudyTablesFrom(const store::StudyStore& store);

// Writes the exports into `out`; returns the number of files written. Throws InputError
// (the database's path) for ids that cannot name files, or a recorded design or
// questionnaire that is damaged.
int ExportStudy(const store::StudyStore& store, const std::filesystem::path& out);

struct ExportSummary {
  int files = 0;              // files written (ExportStudy's count)
  std::filesystem::path out;  // the dataset's folder, as given
  // "wrote <files> files to <out>"
  std::string BriefReport() const;
};

// `facestudy export` as one call: the study in folder `study_dir`, opened for reading
// (store::OpenStudyForReading), exported (ExportStudy) into `out_dir` whole or not at all:
// built under a temporary name and renamed (AtomicFolder). An existing `out_dir` is
// replaced only when it is empty or an earlier dataset (holds dataset_description.json).
// Throws InputError, with `out_dir` as it was, for a study folder that holds no study, an
// `out_dir` that is another folder of the user's, or ExportStudy's errors.
ExportSummary ExportStudyFolder(const std::filesystem::path& study_dir,
                                const std::filesystem::path& out_dir);

}  // namespace facestudy::exporting
