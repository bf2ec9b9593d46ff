#pragma once
// The report of a design of several questions per trial: first the table labs publish,
// a row per pair of conditions and a column per question ("ours vs baseline: lip sync
// 78 % [71, 84], BF10 = 412; realism ..."), with each question's ranking; then each
// question's own section of every pair (pair_report.h). Also results.json's "questions"
// and one pairs_<question>.csv per question.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "analysis/report/report_document.h"
#include "analysis/study/study_analysis.h"

namespace facestudy::report {

// The section "The study's answer, question by question" and one section per question;
// nothing for a design of one question (results.questions empty).
void AddQuestionReport(const study::StudyResults& results, Document& doc);

// results.json's "questions": [{id, prompt, pairs (PairAnalysisJson), ranking
// (RankingJson, or null)}], in the plan's order.
nlohmann::json QuestionsJson(const std::vector<study::QuestionResult>& questions);

// The plain-text lines of the console: per question, one line per pair
// ("lipsync: ours vs baseline: 78 % [71, 84], BF10 = 412, p (Holm) = 0.003").
std::string QuestionHeadlines(const std::vector<study::QuestionResult>& questions);

}  // namespace facestudy::report
