#pragma once
// The paper's analysis (section 3.3) of a 2AFC preference study, plus what a reviewer
// would ask today: effect sizes with confidence intervals, sphericity corrections,
// multiple-comparison corrections, side bias, and a trial-level mixed model.

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "analysis/stats/bayes_factor.h"
#include "analysis/stats/glmm.h"
#include "analysis/stats/tests.h"
#include "analysis/study/condition_ranking.h"
#include "analysis/study/exclusions.h"
#include "analysis/study/pair_analysis.h"
#include "analysis/study/study_tables.h"

namespace facestudy::study {

struct StudyAnalysisOptions {
  double alpha = 0.05;  // the critical p value, 0 < alpha < 1
  bool mixed_model = true;
  // Apply the plan's exclusion rules first (tables.plan.exclusions); false: analyse
  // everyone (`analyze --no-exclusions`). Catch trials are left out either way.
  bool exclusions = true;
  // Of StudyResults::pairs; empty conditions: the ranking's order (the design's, then the
  // trials').
  PairAnalysisOptions pairs;
};

struct ExpressionResult {
  std::string expression;
  int n = 0;  // participants with trials of this expression
  double mean = 0, sem = 0;
  double t = 0, df = 0, p = 1;  // with StudyResults::tail, for the preference for A
  double p_holm = 1;
  double cohen_d = 0, d_ci_low = 0, d_ci_high = 0;
  // JZS Bayes factors of the same test (Cauchy prior, r = sqrt(2)/2, as R's ttestBF):
  // bf_plus0 for "prefers A" (delta > 0) against chance, the one beside the one-tailed p;
  // bf10 two-sided. NaN where t is undefined or infinite.
  double bf10 = NAN, bf_plus0 = NAN;
  double bf_minus0 = NAN;    // for "prefers B" (delta < 0), beside a test toward B
  bool significant = false;  // p < alpha, uncorrected (as the paper)
};

struct CorrelationResult {
  std::string x, y;
  int n = 0;
  std::optional<double> r;  // empty: undefined (a constant column)
  double p = 1, ci_low = 0, ci_high = 0;
  std::optional<double> spearman;
};

struct SideBias {
  std::string participant;
  int left = 0, n = 0;
  double p = 1, p_holm = 1;
};

struct PaperRow {
  std::string statistic, paper, ours;
};

// One question of a design of several: its pairs and its ranking, each as for the first.
struct QuestionResult {
  std::string id, prompt;  // prompt: empty where the plan does not give it
  PairAnalysis pairs;
  std::optional<ConditionRanking> ranking;
};

struct StudyResults {
  std::vector<std::string> participants, expressions;
  Eigen::MatrixXd preference;  // participants x expressions, fraction choosing A; NaN if no trials
  std::vector<ExpressionResult> per_expression;
  std::vector<double> head_speed_mm_s;  // per expression, NaN without metrics
  double overall_mean = 0;
  stats::RmAnova rm_anova;
  std::vector<std::string> rm_excluded;  // participants missing an expression
  std::vector<CorrelationResult> correlations;
  std::vector<int> blocks;
  Eigen::MatrixXd block_means;  // expressions x blocks, mean preference over participants
  stats::Contrast block_trend;
  std::vector<SideBias> side_bias;
  std::optional<stats::GlmmFit> glmm;
  std::vector<PaperRow> paper_table;
  std::vector<std::string> notes;  // what limits the analysis, for the report
  std::optional<WeightCourses> figure5;
  // The pair the per-expression analysis is of ("A" preferred to "B" in the paper): with
  // more than one condition pair in the trials, the first pair of the ranking's order.
  std::string condition_a = "A", condition_b = "B";
  std::optional<ConditionRanking> ranking;  // every condition, every design
  PairAnalysis pairs;  // every condition pair of the trials, each tested (pair_analysis.h)
  AnalysisPlan plan;   // the tables' (the study's declared analysis, or the default)
  // A design of several questions (trials naming more than one): every question's pairs
  // and ranking, in the plan's order; the sections above are of the first question's
  // answers. Empty for a design of one question.
  std::vector<QuestionResult> questions;
  // The per-expression tests' alternative: the plan's tails toward condition_a (kGreater)
  // or condition_b (kLess), or kTwo.
  stats::Tail tail = stats::Tail::kTwo;
  // Who the plan's rules excluded (its `kept` emptied), when rules were applied or the
  // trials held catch trials; nullopt otherwise.
  std::optional<ExclusionResult> exclusion;
};

// Throws InputError when nothing can be analysed (fewer than 2 participants, ...), and
// InputError("`alpha`", 0, "must lie between 0 and 1") for an alpha outside (0, 1) or NaN,
// before anything else.
StudyResults AnalyzeStudy(const StudyTables& tables, const StudyAnalysisOptions& options = {});

}  // namespace facestudy::study
