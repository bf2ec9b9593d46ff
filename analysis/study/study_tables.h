#pragma once
// The tables a study analysis takes. The trial, participant and metrics tables are the
// formats layer's (facestudy/formats/study_tables.h: their one reader and writer); this
// header adds what only the analysis needs: the bundle of tables, and the morph-weight
// courses of one expression for the paper's Figure 5.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/study/analysis_plan.h"
#include "facestudy/formats/study_tables.h"

namespace facestudy::study {

using formats::Covariates;
using formats::ExpressionMetrics;
using formats::ParticipantInfo;
using formats::Trial;

// The morph-weight time courses of one expression for both techniques (the paper's
// Figure 5), read from a stimulus set's weights CSVs.
struct WeightCourses {
  std::string expression;
  std::vector<double> time_s;                   // F, s
  std::vector<std::string> labels_a, labels_b;  // KA, KB basis labels
  std::vector<std::vector<double>> a, b;        // KA x F, KB x F weights
};

struct StudyTables {
  std::vector<Trial> trials;
  std::vector<ParticipantInfo> participants;  // may be empty
  std::vector<ExpressionMetrics> metrics;     // may be empty
  std::vector<std::string> notes;             // what the readers noticed
  // The conditions in the design's order (the stimulus manifest's), when known; the
  // ranking and the choice of the per-expression analysis's pair follow it, and conditions
  // it does not list come after, in the order the trials name them.
  std::vector<std::string> conditions;
  Covariates covariates;                 // the stimulus set's, when known
  std::optional<WeightCourses> figure5;  // when a stimulus manifest is at hand
  // The analysis the study declared (its protocol's), or the default plan.
  AnalysisPlan plan;
};

// The weights of `expression` in the stimulus set whose manifest.json is `manifest`, from
// the CSVs it lists under "weights" (read by formats::ReadWeightsCsv; time_s as the A
// file holds it). nullopt when the expression or its weight files are absent; throws
// InputError for a broken manifest or a broken weights CSV.
std::optional<WeightCourses> ReadWeightCourses(const std::filesystem::path& manifest,
                                               const std::string& expression);

}  // namespace facestudy::study
