#pragma once
// The analysis of every condition pair of a study's 2AFC trials, whatever the design: per
// pair, per item and over items, the trials won by the pair's first condition with their
// exact (Clopper-Pearson) interval, and the participants' proportions tested against
// chance (t test with the declared tails, Cohen's d with its interval, JZS Bayes
// factors), Holm-corrected over the pairs. This is the table a lab publishes ("ours vs
// lowres: 78 % [71, 84], t(29) = 6.1, BF10 = 412"); the paper's per-expression analysis
// (study_analysis.h) is of one pair and stays as it is. Not here yet: several questions
// per trial, XAB trials (closer to the reference), the ANOVA over items per pair.

#include <cmath>
#include <string>
#include <vector>

#include "analysis/stats/bayes_factor.h"
#include "analysis/stats/binomial.h"
#include "analysis/stats/tests.h"
#include "analysis/study/study_tables.h"

namespace facestudy::study {

struct PairAnalysisOptions {
  // The conditions' order. A pair's first condition is the one listed earlier, and the
  // pairs follow the order of their first, then their second, condition; conditions not
  // listed come after the listed ones, in the order the trials name them (condition_a,
  // then condition_b, trial by trial). Empty: the pairs in the order the trials first
  // name them, a pair's first condition the condition_a of its first trial.
  std::vector<std::string> conditions;
  // The t tests' alternative, for the proportion preferring the pair's first condition:
  // kTwo (!= 0.5), kGreater (> 0.5: the first preferred), kLess (< 0.5).
  stats::Tail tail = stats::Tail::kTwo;
  // Set: one tail toward this condition, over `tail`: kGreater for a pair whose first it
  // is, kLess for a pair whose second it is, two tails for a pair without it.
  std::string toward;
  // The family over the pairs (of the cells over every item, and of each item's cells):
  // "holm", "bonferroni" or "none".
  std::string correction = "holm";
  double confidence = 0.95;  // of every interval (proportion, Cohen's d); 0 < confidence < 1
  // The items' order: these first (those the trials have), then the metrics' order, then
  // as the trials name them. AnalyzeStudy gives its own expressions' order.
  std::vector<std::string> items;
};

// One pair over one item, or over every item (`item` empty).
struct PairCell {
  std::string item;
  int trials = 0, wins = 0;  // wins: trials choosing the pair's first condition
  double proportion = NAN;   // wins / trials; NaN without trials
  // The exact interval of `proportion` at the options' confidence, two-sided whatever the
  // tail ([0, 1] without trials).
  stats::ProportionInterval interval;
  // Each participant's proportion of his trials of this pair (and item) choosing the
  // first condition, tested against 0.5: n participants, mean, t, df, p with the
  // options' tail, Cohen's d = (mean - 0.5) / sd with its interval at the options'
  // confidence. With fewer than 2 participants t, p and d are NaN (and a note says so).
  stats::OneSampleT test;
  // p corrected over the pairs (PairAnalysis::correction; "none": p itself): of the cells
  // over every item among themselves, and of the cells of one item among themselves. NaN
  // where the test is undefined (not counted).
  double p_adjusted = NAN;
  // JZS Bayes factors of `test` (Cauchy prior r = sqrt(2)/2, as BayesFactor's ttestBF):
  // bf10 two-sided, bf_plus0 for "the first preferred", bf_minus0 for "the second
  // preferred"; NaN where t is undefined or infinite.
  stats::JzsBayesFactor bayes;
};

struct PairResult {
  std::string first, second;              // the pair's conditions; proportions are of `first`
  stats::Tail tail = stats::Tail::kTwo;   // of this pair's tests (options' tail and toward)
  std::vector<std::string> participants;  // those with trials of the pair, as the trials name them
  PairCell overall;             // pooled over items (a participant's trials of every item)
  std::vector<PairCell> items;  // per item with trials of the pair, in the study's item order
};

struct PairAnalysis {
  stats::Tail tail = stats::Tail::kTwo;     // as the options declared
  std::string toward, correction = "holm";  // as the options declared
  // An XAB design: a trial's choice is the candidate closer to the item's reference, so a
  // share is of the first candidate chosen as closer (the report says so).
  bool xab = false;
  double confidence = 0.95;
  // The items: the metrics' order, then the trials' order (as StudyResults::expressions).
  std::vector<std::string> items;
  std::vector<PairResult> pairs;   // every pair in the trials, in the options' order
  std::vector<std::string> notes;  // an undefined test, a trial of a condition against itself
};

// Every condition pair of `tables.trials` (a trial's condition_a against its
// condition_b; the pair of a trial that names them the other way round is the same
// pair). Trials of a condition against itself are left out (noted). Throws InputError
// for a confidence outside (0, 1) (or NaN), naming `confidence`, or an unknown correction,
// naming `correction`. No trials: no pairs.
PairAnalysis AnalyzePairs(const StudyTables& tables, const PairAnalysisOptions& options = {});

}  // namespace facestudy::study
