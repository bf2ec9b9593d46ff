#include "analysis/study/study_analysis.h"

#include "facestudy/common/number_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <map>
#include <set>

#include "analysis/study/study_correlations.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"

namespace facestudy::study {

namespace {

std::string FormatR(const CorrelationResult& c) {
  if (!c.r) return "undefined (constant)";
  return "r = " + ReportNumber("%.3f", *c.r) + " (n = " + std::to_string(c.n) +
         ", p = " + ReportNumber("%.3g", c.p) + ")";
}

int IndexOf(const std::vector<std::string>& v, const std::string& s) {
  auto it = std::find(v.begin(), v.end(), s);
  return it == v.end() ? -1 : static_cast<int>(it - v.begin());
}

// The participants and expressions in their orders, and the blocks.
void Order(const StudyTables& tables, StudyResults& R) {
  R.notes.insert(R.notes.begin(), tables.notes.begin(), tables.notes.end());
  if (tables.plan.paper) R.figure5 = tables.figure5;  // the paper's figure, where declared
  // Expressions in the metrics' order when given, then in order of appearance.
  for (const auto& m : tables.metrics)
    if (IndexOf(R.expressions, m.expression) < 0) R.expressions.push_back(m.expression);
  std::vector<std::string> seen_expr;
  std::set<int> blocks;
  for (const auto& t : tables.trials) {
    if (IndexOf(R.participants, t.participant) < 0) R.participants.push_back(t.participant);
    if (IndexOf(seen_expr, t.expression) < 0) seen_expr.push_back(t.expression);
    blocks.insert(t.block);
  }
  std::vector<std::string> ordered;
  for (const auto& e : R.expressions)
    if (IndexOf(seen_expr, e) >= 0) ordered.push_back(e);
  for (const auto& e : seen_expr)
    if (IndexOf(ordered, e) < 0) ordered.push_back(e);
  R.expressions = ordered;
  R.blocks.assign(blocks.begin(), blocks.end());
  const int P = static_cast<int>(R.participants.size());
  if (P < 2)
    throw InputError("trials", 0, "need at least 2 participants, found " + std::to_string(P));
}

// Trials counted per expression, block and participant, and per participant's side.
struct Tallies {
  Eigen::MatrixXd bchosen, bcount;                  // E*B x P
  std::map<std::string, std::pair<int, int>> left;  // participant -> (left responses, n)
};

Tallies Tally(const StudyTables& tables, StudyResults& R) {
  [[maybe_unused]] const int P = static_cast<int>(R.participants.size()),
                             E = static_cast<int>(R.expressions.size()),
                             B = static_cast<int>(R.blocks.size());
  Tallies t;
  t.bchosen = Eigen::MatrixXd::Zero(E * B, P), t.bcount = Eigen::MatrixXd::Zero(E * B, P);
  for (const auto& tr : tables.trials) {
    const int p = IndexOf(R.participants, tr.participant),
              e = IndexOf(R.expressions, tr.expression);
    const int b = static_cast<int>(std::lower_bound(R.blocks.begin(), R.blocks.end(), tr.block) -
                                   R.blocks.begin());
    t.bchosen(e * B + b, p) += tr.chose_a, t.bcount(e * B + b, p) += 1;
    auto& l = t.left[tr.participant];
    l.first += tr.response_left, l.second += 1;
  }
  // The scores as the export writes them: one computation for both.
  const formats::PreferenceScores scores =
      formats::ScorePreferences(tables.trials, R.participants, R.expressions);
  R.preference = Eigen::MatrixXd::Constant(P, E, std::nan(""));
  for (int p = 0; p < P; ++p)
    for (int e = 0; e < E; ++e)
      R.preference(p, e) = scores.score[static_cast<size_t>(p)][static_cast<size_t>(e)];

  return t;
}

void TestExpressions(const StudyAnalysisOptions& options, StudyResults& R) {
  [[maybe_unused]] const int P = static_cast<int>(R.participants.size()),
                             E = static_cast<int>(R.expressions.size()),
                             B = static_cast<int>(R.blocks.size());
  // Per-expression t tests against chance, with the plan's tails.
  std::vector<double> pvals;
  double overall = 0;
  int overall_n = 0;
  for (int e = 0; e < E; ++e) {
    std::vector<double> x;
    for (int p = 0; p < P; ++p)
      if (!std::isnan(R.preference(p, e))) x.push_back(R.preference(p, e));
    const stats::OneSampleT t = stats::OneSampleTTest(x, 0.5, R.tail);
    ExpressionResult r;
    r.expression = R.expressions[e];
    r.n = t.n, r.mean = t.mean, r.sem = t.sem, r.t = t.t, r.df = t.df, r.p = t.p;
    r.cohen_d = t.cohen_d, r.d_ci_low = t.d_ci_low, r.d_ci_high = t.d_ci_high;
    if (t.n >= 2 && std::isfinite(t.t)) {
      const stats::JzsBayesFactor bf = stats::JzsOneSample(t.t, t.n);
      r.bf10 = bf.bf10, r.bf_plus0 = bf.bf_plus0, r.bf_minus0 = bf.bf_minus0;
    }
    r.significant = t.n >= 2 && t.p < options.alpha;
    if (t.n < 2) R.notes.push_back(r.expression + ": fewer than 2 participants, no t test");
    if (t.n >= 2 && std::isnan(t.t))
      R.notes.push_back(r.expression +
                        ": t is undefined: every participant's preference is exactly 0.5 (no "
                        "variance)");
    R.per_expression.push_back(r);
    pvals.push_back(t.p);
    for (double v : x) overall += v, ++overall_n;
  }
  R.overall_mean = overall_n ? overall / overall_n : std::nan("");
  const std::vector<double> holm = stats::Holm(pvals);
  for (int e = 0; e < E; ++e) R.per_expression[e].p_holm = holm[e];
}

void TestRepeatedMeasures(StudyResults& R) {
  [[maybe_unused]] const int P = static_cast<int>(R.participants.size()),
                             E = static_cast<int>(R.expressions.size()),
                             B = static_cast<int>(R.blocks.size());
  // Repeated-measures ANOVA over complete participants.
  std::vector<int> complete;
  for (int p = 0; p < P; ++p) {
    bool ok = true;
    for (int e = 0; e < E; ++e) ok &= !std::isnan(R.preference(p, e));
    if (ok)
      complete.push_back(p);
    else
      R.rm_excluded.push_back(R.participants[p]);
  }
  if (!R.rm_excluded.empty())
    R.notes.push_back(std::to_string(R.rm_excluded.size()) +
                      " participant(s) lack some expressions and are left out of the "
                      "repeated-measures tests (kept elsewhere)");
  Eigen::MatrixXd Y(complete.size(), E);
  for (size_t i = 0; i < complete.size(); ++i)
    Y.row(static_cast<Eigen::Index>(i)) = R.preference.row(complete[i]);
  if (complete.size() >= 2 && E >= 2)
    R.rm_anova = stats::RepeatedMeasuresAnova(Y);
  else
    R.notes.push_back("repeated-measures ANOVA needs 2 complete participants and 2 expressions");
}

void TestBlocksAndSides(const Tallies& t, StudyResults& R) {
  [[maybe_unused]] const int P = static_cast<int>(R.participants.size()),
                             E = static_cast<int>(R.expressions.size()),
                             B = static_cast<int>(R.blocks.size());
  // Learning across blocks: mean preference per expression and block, linear trend with
  // expressions as the repeated unit.
  R.block_means = Eigen::MatrixXd::Constant(E, B, std::nan(""));
  for (int e = 0; e < E; ++e)
    for (int b = 0; b < B; ++b) {
      double s = 0;
      int n = 0;
      for (int p = 0; p < P; ++p)
        if (t.bcount(e * B + b, p) > 0) s += t.bchosen(e * B + b, p) / t.bcount(e * B + b, p), ++n;
      if (n) R.block_means(e, b) = s / n;
    }
  if (B >= 2 && !R.block_means.hasNaN())
    R.block_trend = stats::LinearTrend(R.block_means);
  else if (B >= 2)
    R.notes.push_back("block trend not tested: some expression lacks trials in some block");

  // Side bias: does a participant press one side more often than chance?
  std::vector<double> sp;
  for (const auto& name : R.participants) {
    const auto& l = t.left.at(name);
    SideBias s{name, l.first, l.second, stats::BinomialTestTwoSided(l.first, l.second), 1};
    R.side_bias.push_back(s);
    sp.push_back(s.p);
  }
  const auto sh = stats::Holm(sp);
  for (size_t i = 0; i < R.side_bias.size(); ++i) R.side_bias[i].p_holm = sh[i];
}

void FitMixedModel(const StudyTables& tables, const StudyAnalysisOptions& options,
                   StudyResults& R) {
  [[maybe_unused]] const int P = static_cast<int>(R.participants.size()),
                             E = static_cast<int>(R.expressions.size()),
                             B = static_cast<int>(R.blocks.size());
  // Trial-level logistic mixed model: random intercepts for participants and expressions.
  if (options.mixed_model && E >= 2) {
    stats::GlmmData d;
    d.levels1 = P, d.levels2 = E;
    d.X = Eigen::MatrixXd::Ones(static_cast<Eigen::Index>(tables.trials.size()), 1);
    d.x_names = {"intercept"};
    for (const auto& t : tables.trials) {
      d.y.push_back(t.chose_a);
      d.group1.push_back(IndexOf(R.participants, t.participant));
      d.group2.push_back(IndexOf(R.expressions, t.expression));
    }
    R.glmm = stats::FitLogisticGlmm(d);
  }
}

void ComparePaper(StudyResults& R) {
  [[maybe_unused]] const int P = static_cast<int>(R.participants.size()),
                             E = static_cast<int>(R.expressions.size()),
                             B = static_cast<int>(R.blocks.size());
  // The paper's statistics beside ours.
  int sig = 0;
  for (const auto& e : R.per_expression) sig += e.significant;
  R.paper_table.push_back({"expressions preferring A (one-tailed t, p < .05)", "6 of 12",
                           std::to_string(sig) + " of " + std::to_string(E)});
  R.paper_table.push_back({"RM ANOVA, expression", "F(11, 198) = 2.4",
                           "F(" + ReportNumber("%g", R.rm_anova.df1) + ", " +
                               ReportNumber("%g", R.rm_anova.df2) +
                               ") = " + ReportNumber("%.3g", R.rm_anova.F) +
                               ", p = " + ReportNumber("%.3g", R.rm_anova.p)});
  auto find_corr = [&](const std::string& x, const std::string& y) -> const CorrelationResult* {
    for (const auto& c : R.correlations)
      if (c.x == x && c.y == y) return &c;
    return nullptr;
  };
  const struct {
    const char *x, *y, *label, *paper;
  } rows[] = {
      {"preference", "duration_s", "r(duration, preference)", "r = 0.782 (n = 12)"},
      {"preference", "head_speed_mm_s", "r(head speed, preference)", "r = -0.646 (n = 12)"},
      {"preference", "mesh_difference_mm", "r(mesh difference, preference)", "r = 0.254 (n.s.)"},
      {"male", "exp_games", "r(male, 3D games experience)", "r = 0.601 (n = 19)"},
      {"male", "exp_graphics", "r(male, computer graphics experience)", "r = 0.651"},
      {"exp_animated_movies", "preference", "r(animated movies experience, preference)",
       "r = -0.566"}};
  for (const auto& row : rows) {
    const CorrelationResult* c = find_corr(row.x, row.y);
    R.paper_table.push_back({row.label, row.paper, c ? FormatR(*c) : "not available (no table)"});
  }
  R.paper_table.push_back({"linear trend over blocks", "F(1, 11) = 3.328 (n.s.)",
                           B >= 2 ? "F(1, " + ReportNumber("%g", R.block_trend.df2) +
                                        ") = " + ReportNumber("%.3f", R.block_trend.F) +
                                        ", p = " + ReportNumber("%.3g", R.block_trend.p)
                                  : "one block only"});
}

// The tables of one condition pair: all of them when the trials hold one pair, else the
// first pair of the ranking's order (noted).
StudyTables OnePair(const StudyTables& tables, StudyResults& R) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const Trial& t : tables.trials)
    if (std::find(pairs.begin(), pairs.end(), std::pair{t.condition_a, t.condition_b}) ==
        pairs.end())
      pairs.push_back({t.condition_a, t.condition_b});
  // The first pair in the design's order: by the rank of its conditions in R.ranking's.
  static const std::vector<std::string> kNone;
  const std::vector<std::string>& order = R.ranking ? R.ranking->conditions : kNone;
  auto rank = [&](const std::pair<std::string, std::string>& q) {
    return std::pair{std::find(order.begin(), order.end(), q.first) - order.begin(),
                     std::find(order.begin(), order.end(), q.second) - order.begin()};
  };
  std::stable_sort(pairs.begin(), pairs.end(),
                   [&](const auto& x, const auto& y) { return rank(x) < rank(y); });
  R.condition_a = pairs.front().first, R.condition_b = pairs.front().second;
  if (pairs.size() == 1) return tables;
  StudyTables one = tables;
  one.trials.clear();
  for (const Trial& t : tables.trials)
    if (t.condition_a == R.condition_a && t.condition_b == R.condition_b) one.trials.push_back(t);
  R.notes.push_back("The trials compare " + std::to_string(pairs.size()) +
                    " pairs of conditions: the per-item analysis (t tests, ANOVA, "
                    "correlations, mixed model) is of " +
                    R.condition_a + " against " + R.condition_b +
                    " alone; every condition is ranked under 'conditions'.");
  return one;
}

// The questions the trials answer: the plan's order, then the trials'. A design of one
// question (every trial's question empty) answers one.
std::vector<std::string> QuestionsOf(const StudyTables& t) {
  std::vector<std::string> seen;
  for (const Trial& x : t.trials)
    if (std::find(seen.begin(), seen.end(), x.question) == seen.end()) seen.push_back(x.question);
  std::vector<std::string> out;
  for (const auto& [id, prompt] : t.plan.questions)
    if (std::find(seen.begin(), seen.end(), id) != seen.end()) out.push_back(id);
  for (const std::string& q : seen)
    if (std::find(out.begin(), out.end(), q) == out.end()) out.push_back(q);
  return out;
}

// `t` with the trials answering question `q` alone.
StudyTables OfQuestion(const StudyTables& t, const std::string& q) {
  StudyTables out = t;
  out.trials.clear();
  for (const Trial& x : t.trials)
    if (x.question == q) out.trials.push_back(x);
  return out;
}

// The pairs and ranking of every question after the first (the first's are R.pairs and
// R.ranking), in `questions`' order. Pure: AnalyzeStudy runs it beside the first's.
std::vector<QuestionResult> FurtherQuestions(const StudyTables& answered,
                                             const std::vector<std::string>& questions,
                                             const PairAnalysisOptions& pair_options,
                                             const RankingOptions& ranking,
                                             const AnalysisPlan& plan) {
  std::vector<QuestionResult> out;
  for (size_t k = 1; k < questions.size(); ++k) {
    QuestionResult r;
    r.id = questions[k];
    const StudyTables t = OfQuestion(answered, r.id);
    r.pairs = AnalyzePairs(t, pair_options);
    r.pairs.xab = plan.kind == "xab";
    r.ranking = RankConditions(t.trials, ranking, t.conditions);
    out.push_back(std::move(r));
  }
  return out;
}

// R.questions: the first question's (R.pairs, R.ranking), then `further`, with prompts.
void CollectQuestions(const std::vector<std::string>& questions,
                      std::vector<QuestionResult> further, StudyResults& R) {
  QuestionResult first;
  first.id = questions.front(), first.pairs = R.pairs, first.ranking = R.ranking;
  R.questions.push_back(std::move(first));
  for (QuestionResult& q : further) R.questions.push_back(std::move(q));
  for (QuestionResult& q : R.questions)
    for (const auto& [id, prompt] : R.plan.questions)
      if (id == q.id) q.prompt = prompt;
  R.notes.push_back("The trials answer " + std::to_string(questions.size()) +
                    " questions: each is analysed in its own section; the per-expression "
                    "analysis is of the first, '" +
                    questions.front() + "'.");
}

// The plan's exclusions applied to `tables` (nobody left out unless `apply`; catch trials
// always), recorded in R; the tables to analyse.
StudyTables Excluded(const StudyTables& tables, bool apply, StudyResults& R) {
  const bool catches = std::any_of(tables.trials.begin(), tables.trials.end(),
                                   [](const Trial& t) { return t.catch_correct >= 0; });
  if (!catches && !apply && !tables.plan.exclusions.empty()) {
    StudyTables all = tables;
    all.notes.push_back("The protocol's exclusion rules were not applied (analysis of everyone).");
    return all;
  }
  if (!catches && (!apply || tables.plan.exclusions.empty())) return tables;
  ExclusionResult x =
      ApplyExclusions(tables, apply ? tables.plan.exclusions : std::vector<ExclusionRule>{});
  StudyTables kept = std::move(x.kept);
  x.kept = {};
  if (!apply && !tables.plan.exclusions.empty())
    kept.notes.push_back("The protocol's exclusion rules were not applied (analysis of everyone).");
  R.exclusion = std::move(x);
  if (kept.trials.empty())
    throw InputError("trials", 0, "the exclusion rules leave no participant");
  return kept;
}

}  // namespace

StudyResults AnalyzeStudy(const StudyTables& given, const StudyAnalysisOptions& options) {
  if (!(options.alpha > 0 && options.alpha < 1))  // NaN too
    throw InputError(OptionField("alpha"), 0, "must lie between 0 and 1");
  StudyResults R;
  if (given.trials.empty()) throw InputError("trials", 0, "no trials to analyse");
  R.plan = given.plan;
  const StudyTables answered = Excluded(given, options.exclusions, R);
  const std::vector<std::string> questions = QuestionsOf(answered);
  const StudyTables all = questions.size() > 1 ? OfQuestion(answered, questions[0]) : answered;
  RankingOptions ranking;
  ranking.mixed_model = options.mixed_model;
  R.ranking = RankConditions(all.trials, ranking, all.conditions);
  if (R.ranking) R.ranking->covariates = CorrelateCovariates(all.trials, all.covariates);
  PairAnalysisOptions pair_options = options.pairs;
  if (pair_options.conditions.empty())
    pair_options.conditions = R.ranking ? R.ranking->conditions : all.conditions;
  if (R.plan.declared) {  // the study's declared tails and correction over the caller's
    pair_options.tail =
        R.plan.tails == "one" && R.plan.toward.empty() ? stats::Tail::kGreater : stats::Tail::kTwo;
    pair_options.toward = R.plan.tails == "one" ? R.plan.toward : "";
    pair_options.correction = R.plan.correction;
  }
  const StudyTables tables = OnePair(all, R);
  R.tail = PlanTail(R.plan, R.condition_a, R.condition_b);
  Order(tables, R);
  if (pair_options.items.empty()) pair_options.items = R.expressions;
  R.pairs = AnalyzePairs(all, pair_options);
  R.pairs.xab = R.plan.kind == "xab";
  // The further questions on a second thread, beside the first question's analysis.
  std::future<std::vector<QuestionResult>> further;
  if (questions.size() > 1)
    further = std::async(std::launch::async, FurtherQuestions, std::cref(answered),
                         std::cref(questions), pair_options, ranking, std::cref(R.plan));
  const Tallies t = Tally(tables, R);
  TestExpressions(options, R);
  TestRepeatedMeasures(R);
  CorrelateStudy(tables, R);
  TestBlocksAndSides(t, R);
  FitMixedModel(tables, options, R);
  if (R.plan.paper) ComparePaper(R);
  if (further.valid()) CollectQuestions(questions, further.get(), R);
  return R;
}

}  // namespace facestudy::study
