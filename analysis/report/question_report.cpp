#include "analysis/report/question_report.h"

#include "analysis/report/pair_report.h"
#include "analysis/report/ranking_report.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/number_text.h"

namespace facestudy::report {

namespace {

// A question as the report names it: its prompt, or its id where the plan has none.
std::string Named(const study::QuestionResult& q) {
  return q.prompt.empty() ? q.id : q.prompt;
}

// The conditions from best to worst by Bradley-Terry worth, with the worths (log-odds
// against the first condition): "ours (0) > baseline (-0.41) > lowres (-1.2)".
std::string RankingText(const study::ConditionRanking& r) {
  const auto& bt = r.bradley_terry;
  if (bt.log_worth.size() != static_cast<Eigen::Index>(r.conditions.size()))
    return "no Bradley-Terry fit (" + bt.message + ")";
  std::vector<size_t> order(r.conditions.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return bt.log_worth[static_cast<Eigen::Index>(a)] > bt.log_worth[static_cast<Eigen::Index>(b)];
  });
  std::string out;
  for (size_t k : order)
    out += (out.empty() ? "" : " > ") + r.conditions[k] + " (" +
           ReportNumber("%.2f", bt.log_worth[static_cast<Eigen::Index>(k)]) + ")";
  return out;
}

// The first question's pairs, in order: each question's cell of the same pair.
const study::PairResult* SamePair(const study::PairAnalysis& a, const study::PairResult& p) {
  for (const study::PairResult& r : a.pairs)
    if (r.first == p.first && r.second == p.second) return &r;
  return nullptr;
}

}  // namespace

void AddQuestionReport(const study::StudyResults& r, Document& doc) {
  if (r.questions.empty()) return;
  const std::vector<study::QuestionResult>& qs = r.questions;
  doc.Heading("The study's answer, question by question");
  std::string asked;
  for (const auto& q : qs) asked += (asked.empty() ? "" : "; ") + q.id + ": \"" + Named(q) + "\"";
  doc.Paragraph(std::to_string(qs.size()) +
                " questions were asked of every trial, in this order: " + asked +
                ". Per pair of conditions and question, the share of trials in which the pair's "
                "first condition was chosen, with its exact 95 % interval, and the Bayes factor "
                "of the test of each participant's share against 50 %.");
  DocTable t{{"pair"}, {}, {}};
  for (const auto& q : qs) t.header.push_back(q.id);
  for (const study::PairResult& p : qs.front().pairs.pairs) {
    std::vector<std::string> row{p.first + " vs " + p.second};
    for (const auto& q : qs) {
      const study::PairResult* same = SamePair(q.pairs, p);
      row.push_back(same ? PairCellSummary(*same, same->overall) : "-");
    }
    t.rows.push_back(std::move(row));
  }
  doc.Table(t);
  std::vector<std::string> rankings;
  for (const auto& q : qs)
    rankings.push_back(q.id + ": " + (q.ranking ? RankingText(*q.ranking) : "not ranked"));
  doc.Paragraph(
      "The conditions ranked per question by their Bradley-Terry worths (log-odds "
      "against the first condition):");
  doc.List(rankings);
  for (const auto& q : qs) AddPairReport(q.pairs, doc, "Question " + q.id + ": " + Named(q));
}

nlohmann::json QuestionsJson(const std::vector<study::QuestionResult>& qs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& q : qs)
    out.push_back({{"id", q.id},
                   {"prompt", q.prompt},
                   {"pairs", PairAnalysisJson(q.pairs)},
                   {"ranking", q.ranking ? RankingJson(*q.ranking) : nlohmann::json(nullptr)}});
  return out;
}

std::string QuestionHeadlines(const std::vector<study::QuestionResult>& qs) {
  std::string out;
  for (const auto& q : qs) {
    const std::string lines = PairHeadlines(q.pairs);
    size_t start = 0;
    while (start < lines.size()) {
      const size_t end = lines.find('\n', start);
      out += q.id + ": " + lines.substr(start, end - start) + "\n";
      start = end == std::string::npos ? lines.size() : end + 1;
    }
  }
  return out;
}

}  // namespace facestudy::report
