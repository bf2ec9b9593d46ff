#include "runner/web/approvals.h"

#include <map>
#include <nlohmann/json.hpp>

#include "analysis/study/exclusions.h"
#include "analysis/study/rating_screening.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "facestudy/formats/study_tables.h"
#include "runner/export/analysis_tables.h"
#include "runner/store/study_folder.h"
#include "runner/web/private_file.h"
#include "runner/web/prolific_ids.h"

namespace facestudy::web {

namespace fs = std::filesystem;

namespace {

// Each excluded participant's broken rules in words: "catch_correct_below 0.75 (0.5)".
std::map<std::string, std::string> ExcludedBy(const ApprovalsOptions& o) {
  exporting::AnalysisInputs in;
  in.study = o.study;
  in.protocol = o.protocol;
  std::map<std::string, std::string> out;
  const study::StudyTables tables = exporting::AnalysisTables(in);
  auto add = [&](const std::string& participant, const std::string& text) {
    std::string& all = out[participant];
    all += (all.empty() ? "" : "; ") + text;
  };
  for (const study::Exclusion& e :
       study::ApplyExclusions(tables, tables.plan.exclusions).exclusions)
    add(e.participant, e.rule + " " + formats::FormatNumber(e.bound) + " (" +
                           formats::FormatNumber(e.value) + ")");
  // A rating study's observers screened out (the study's screening rules, as analyze applies
  // them): rows of participant, rule, value, bound.
  const study::RatingsTable ratings = exporting::RatingsTableOf(o.study);
  if (!ratings.ratings.empty()) {
    const auto rows =
        study::ScreeningExclusionRows(study::ScreenObservers(ratings, ratings.reference));
    for (size_t k = 1; k < rows.size(); ++k)
      add(rows[k][0], rows[k][1] + " " + rows[k][3] + " (" + rows[k][2] + ")");
  }
  return out;
}

// The device check's reasons of a stored check (DeviceCheckJson), joined.
std::string DeviceReasons(const std::string& check) {
  const nlohmann::json j = nlohmann::json::parse(check, nullptr, false);
  std::string out;
  if (j.is_object() && j.contains("reasons") && j["reasons"].is_array())
    for (const auto& r : j["reasons"])
      if (r.is_string()) out += (out.empty() ? "" : " ") + r.get<std::string>();
  return out.empty() ? "the device check failed" : out;
}

}  // namespace

std::string ApprovalsSummary::BriefReport() const {
  std::map<std::string, int> by_reason;
  for (const Review& r : review) ++by_reason[r.reason];
  std::string s = std::to_string(approve.size()) +
                  (approve.size() == 1 ? " submission" : " submissions") + " to approve (" +
                  approve_csv.string() + "); " + std::to_string(review.size()) +
                  " to review first (" + review_csv.string() + ")";
  std::string parts;
  for (const auto& [reason, n] : by_reason)
    parts += (parts.empty() ? "" : ", ") + std::to_string(n) + " " + reason;
  return parts.empty() ? s : s + ": " + parts;
}

ApprovalsSummary WriteApprovals(const ApprovalsOptions& o) {
  const auto store = store::OpenStudyForReading(o.study);
  const std::map<std::string, ProlificId> ids = ReadProlificIds(o.study);
  if (ids.empty())
    throw InputError(o.study.string(), 0,
                     "no participant of this study came by a Prolific link (there is no "
                     "prolific_ids.csv): there is nothing to approve");
  const bool any_trial = store->ResponseCount() > 0;
  const std::map<std::string, std::string> excluded =
      any_trial ? ExcludedBy(o) : std::map<std::string, std::string>{};
  ApprovalsSummary s;
  for (const store::OnlineParticipant& p : store->OnlineParticipants()) {
    const auto id = ids.find(p.participant);
    if (id == ids.end()) continue;
    const std::string& pid = id->second.prolific_pid;
    const auto ex = excluded.find(p.participant);
    if (p.finished && ex == excluded.end()) {
      s.approve.push_back(pid);
    } else if (p.finished) {
      s.review.push_back({pid, p.participant, "excluded", "by the study's rules: " + ex->second});
    } else if (p.device_passed == 0) {
      s.review.push_back({pid, p.participant, "screened out", DeviceReasons(p.device_check)});
    } else {
      s.review.push_back({pid, p.participant, "did not finish",
                          std::to_string(p.trials_answered) + " of " +
                              std::to_string(p.trials_planned) + " trials answered, last seen " +
                              p.last_activity + " UTC"});
    }
  }
  const fs::path out = o.out.empty() ? o.study : o.out;
  std::vector<std::vector<std::string>> approve = {{"participant_id"}};
  for (const std::string& pid : s.approve) approve.push_back({pid});
  std::vector<std::vector<std::string>> review = {
      {"participant_id", "participant", "reason", "detail"}};
  for (const Review& r : s.review)
    review.push_back({r.prolific_pid, r.participant, r.reason, r.detail});
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(out.string(), 0, "cannot make the folder: " + ec.message());
  s.approve_csv = out / "approve.csv";
  s.review_csv = out / "review.csv";
  WritePrivateFile(s.approve_csv, FormatCsv(approve));
  WritePrivateFile(s.review_csv, FormatCsv(review));
  return s;
}

}  // namespace facestudy::web
