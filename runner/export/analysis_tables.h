#pragma once
// The tables a study analysis takes (analysis/study/study_tables.h), assembled from a
// study's store or from files, with what the stimulus set adds: `facestudy analyze` and
// the demo's analysis. analysis/ itself opens no store; this is where the store, the
// trial tables and the stimulus manifest meet.
//
// Figure 5 (the morph weights of one item, technique A above B) shows the item of the
// stimulus set chosen by formats::Figure5Item (stimulus_manifest.h, the rule's one
// definition, which the stimulus set's own weights figure uses too).

#include <filesystem>
#include <string>

#include "analysis/study/ratings.h"
#include "analysis/study/study_tables.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "runner/store/study_store.h"

namespace facestudy::exporting {

// What the stimulus set whose manifest.json is `manifest` adds to `tables`: Figure 5's
// weight courses (formats::Figure5Item; none when its weight files are absent), the covariates, and
// the conditions in the set's order when `tables` has none. Nothing when `manifest` does
// not exist. Throws InputError for a broken manifest or weights CSV.
void AddStimulusSet(study::StudyTables& tables, const std::filesystem::path& manifest);

// The tables of a study's store: its trials and answers and the stimulus set's metrics
// (StudyTablesFrom), and AddStimulusSet of the set the study used (its "stimuli" value).
study::StudyTables AnalysisTables(const store::StudyStore& store);

// Where the analysis reads its tables from (every path as the user gave it).
struct AnalysisInputs {
  std::filesystem::path trials;        // trials.csv (formats::ReadTrials); or `study`
  std::filesystem::path participants;  // participants.csv; empty: the study's answers, or none
  std::filesystem::path metrics;       // metrics.csv or a stimulus manifest.json; empty: the
                                       // study's stimulus set's, or none
  std::filesystem::path study;         // a study folder holding study.sqlite; or `trials`
  // A protocol whose [analysis], [exclusion] and questionnaire give the plan (over the one
  // the study recorded); empty: the study's, or the default plan for `trials`.
  std::filesystem::path protocol;
};

// The tables of `inputs`: the study's (AnalysisTables of its store, read-only) or the
// trials of `trials`; participants and metrics from their files when given, over the
// study's; and AddStimulusSet of the study's stimulus set, or else of `metrics` when it
// is a manifest (.json); the plan of `protocol` when given, and the participants' answers
// checked against its questionnaire. Throws InputError: ("analyze", 0, ...) when neither `trials`
// nor `study` is given; (study, 0, ...) for a study that is a file, has no study.sqlite
// or no recorded trial yet; the readers' errors for broken files.
study::StudyTables AnalysisTables(const AnalysisInputs& inputs);

// A rating study's answers as the ratings analysis takes them (analysis/study/ratings.h):
// one row per rated trial and question (item the trial's, condition the rated one), the
// valid trials in presentation order; file the study's database. No rows for a study whose
// trials are choices. Throws InputError for a folder that holds no study.
study::RatingsTable RatingsTableOf(const std::filesystem::path& study);

}  // namespace facestudy::exporting
