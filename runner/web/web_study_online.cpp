// WebStudy's part for running an online study (web_study.h): counterbalancing cells and
// their places, the device check, consent, the Prolific ids and the dashboard's state.
#include <stdlib.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "analysis/study/exclusions.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "facestudy/formats/study_tables.h"
#include "runner/export/analysis_tables.h"
#include "runner/export/study_export.h"
#include "runner/web/admin_state.h"
#include "runner/web/crypto.h"
#include "runner/web/device_check.h"
#include "runner/web/request_schema.h"
#include "runner/web/web_study.h"

namespace facestudy::web {

using nlohmann::json;

namespace {

// The time the store writes, UTC "YYYY-MM-DD HH:MM:SS", of `t`.
std::string StoreTimeText(WallClock::time_point t) {
  const std::time_t s = WallClock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
  return buf;
}

// Prolific's completion link for `code`.
std::string ProlificCompletionUrl(const std::string& code) {
  return "https://app.prolific.com/submissions/complete?cc=" + code;
}

}  // namespace

void WebStudy::LoadPlaces() {
  for (const store::OnlineParticipant& o : store_.OnlineParticipants()) {
    Place& place = places_[o.participant];
    place.cell = o.cell;
    place.finished = o.finished;
    place.screened_out = o.device_passed == 0;
    place.device_passed = o.device_passed == 1;
    place.consented = !o.consented.empty();
    place.answered = o.trials_answered;
    place.last_seen = StoreTime(o.last_activity);
  }
}

std::vector<schedule::PlannedTrial> WebStudy::PlanFor(const std::string& id) {
  if (p_.online.cells == 0) return schedule::MakeSchedule(p_, id);
  const auto known = places_.find(id);
  if (known != places_.end() && known->second.cell > 0)
    return schedule::CellSchedule(p_, known->second.cell);
  const int cell = CellToGive(places_, p_.online, now_());
  if (cell < 0)
    throw WebError(409,
                   "This study has all the participants it needs. Thank you for your interest.");
  places_[id].cell = cell;
  return schedule::CellSchedule(p_, cell);
}

void WebStudy::Seen(const std::string& id) {
  places_[id].last_seen = now_();
}

void WebStudy::KeepProlificId(const std::string& id, const json& j) {
  if (prolific_ids_.count(id)) return;
  ProlificId pid;
  pid.prolific_pid = TextField(j, "PROLIFIC_PID", kMaxIdLength);
  if (HasField(j, "STUDY_ID")) pid.study_id = TextField(j, "STUDY_ID", kMaxIdLength);
  if (HasField(j, "SESSION_ID")) pid.session_id = TextField(j, "SESSION_ID", kMaxIdLength);
  pid.joined = StoreTimeText(now_());
  std::map<std::string, ProlificId> next = prolific_ids_;
  next[id] = pid;
  try {
    WriteProlificIds(study_, next);  // first on disk, then believed
  } catch (const InputError& e) {    // the server's trouble (a full disk): the page retries
    throw WebError(503, std::string("the study cannot keep its Prolific ids now: ") + e.problem());
  }
  prolific_ids_ = std::move(next);
}

std::string WebStudy::OnlineJoinJson(const std::string& id) const {
  const Place& place = places_.at(id);
  json j = {{"consent", p_.online.consent},         {"consented", place.consented},
            {"device_clip", device_clip_},          {"screened_out", place.screened_out},
            {"device_passed", place.device_passed}, {"cell", place.cell}};
  return j.dump();
}

void WebStudy::CheckOnlineGate(const std::string& id) const {
  const auto it = places_.find(id);
  if (it == places_.end()) return;
  if (it->second.screened_out)
    throw WebError(403, "the device check turned this browser away: see its message");
  if (!p_.online.consent.empty() && !it->second.consented)
    throw WebError(403, "consent has not been given");
}

std::string WebStudy::Device(const std::string& token, const std::string& body) {
  const std::string id = Participant(token);
  const json j = ParseBody(body, {"webcodecs", "audio", "width", "height", "refresh_hz", "decode_s",
                                  "clip_s", "mobile", "touch"});
  const DeviceFindings f = ParseDeviceFindings(j);
  const DeviceVerdict v = JudgeDevice(p_, f, p_.design.xab() ? 3 : 2);
  std::lock_guard<std::mutex> lock(mutex_);
  Place& place = places_[id];
  if (place.device_passed && !v.passed) {  // a reload's check never undoes a pass
    Seen(id);
    return json{{"passed", true}, {"failed", v.failed}, {"reasons", json::array()}}.dump();
  }
  store_.SaveDeviceCheck(id, v.passed, DeviceCheckJson(f, v));
  place.screened_out = !v.passed;
  place.device_passed = v.passed;
  Seen(id);
  json reply = {{"passed", v.passed}, {"failed", v.failed}, {"reasons", v.reasons}};
  if (!v.passed) {
    reply["screen_out_code"] = p_.online.screen_out_code;
    const bool prolific = prolific_ids_.count(id) > 0;
    reply["screen_out_url"] = prolific && !p_.online.screen_out_code.empty()
                                  ? ProlificCompletionUrl(p_.online.screen_out_code)
                                  : std::string();
  }
  return reply.dump();
}

std::string WebStudy::Consent(const std::string& token, const std::string& body) {
  const std::string id = Participant(token);
  const json j = ParseBody(body, {"accepted"});
  if (!BoolField(j, "accepted"))
    throw WebError(400, "field 'accepted' must be true: a page sends consent only when given");
  std::lock_guard<std::mutex> lock(mutex_);
  store_.SetConsented(id);
  places_[id].consented = true;
  Seen(id);
  return R"({"consented":true})";
}

std::string WebStudy::AdminState(bool show_results) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Once a second per open dashboard would hold the store from the participants: the
  // state is made at most every 2 s, however many dashboards ask.
  const WallClock::time_point now = now_();
  if (!admin_cache_.empty() && admin_cache_results_ == show_results &&
      now - admin_cache_time_ < std::chrono::seconds(2))
    return admin_cache_;
  AdminInputs in{p_, store_.OnlineParticipants(), places_, now_(), show_results};
  try {
    const study::StudyTables tables = exporting::AnalysisTables(store_);
    if (!tables.trials.empty()) {
      const study::ExclusionResult r = study::ApplyExclusions(tables, p_.analysis.exclusions);
      for (const study::Exclusion& e : r.exclusions)
        in.excluded_by[e.participant].push_back(e.rule);
    }
    if (show_results) in.trials = store_.Trials();
  } catch (const std::exception& e) {
    in.notes.push_back(std::string("exclusions not evaluated: ") + e.what());
  }
  admin_cache_ = AdminStateJson(in);
  admin_cache_time_ = now, admin_cache_results_ = show_results;
  return admin_cache_;
}

std::string WebStudy::ExportTrialsCsv() {
  namespace fs = std::filesystem;
  // Written by the export's own writer into a folder only this user can enter (mkdtemp:
  // 0700), read back, removed.
  std::string dir_name = (fs::temp_directory_path() / "facestudy-trials-XXXXXX").string();
  if (!::mkdtemp(dir_name.data())) throw WebError(503, "no temporary folder for the export");
  const fs::path dir = dir_name, tmp = dir / "trials.csv";
  std::string bytes;
  try {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      formats::WriteTrials(exporting::StudyTablesFrom(store_).trials, tmp);
    }
    std::ifstream in(tmp, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (...) {
    std::error_code ec;
    fs::remove_all(dir, ec);
    throw;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return bytes;
}

}  // namespace facestudy::web
