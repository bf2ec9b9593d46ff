#pragma once
// The session store: one SQLite database per study (<study>/study.sqlite), WAL journal,
// synchronous=FULL, one committed transaction per trial, so a session killed at any
// moment keeps every answered trial and resumes at the first unanswered one; a UNIQUE
// constraint makes recording a trial twice impossible. Schema versioned (schema_version).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "runner/schedule/schedule.h"

struct sqlite3;

namespace facestudy::store {

inline constexpr int kSchemaVersion = 1;

struct SessionInfo {
  std::string machine, driver, timing_mode, program_version;
  double measured_refresh_hz = 0;
};

struct TrialRecord {
  std::string participant, expression;
  int block = 0, trial = 0;
  bool a_left = false, response_left = false;
  int chose_a = 0;
  double rt_s = 0;
  int frames_shown = 0, frames_dropped = 0;
};

class StudyStore {
 public:
  // Opens or creates <dir>/study.sqlite. Throws InputError(dir) if it cannot, and for a
  // database of a newer schema.
  explicit StudyStore(const std::filesystem::path& dir);
  ~StudyStore();
  StudyStore(const StudyStore&) = delete;
  StudyStore& operator=(const StudyStore&) = delete;

  // Study-wide settings (protocol name, stimulus set, seed), set once.
  void SetStudyValue(const std::string& key, const std::string& value);
  std::string StudyValue(const std::string& key) const;

  bool HasParticipant(const std::string& id) const;
  bool IsFinished(const std::string& id) const;
  // Writes the plan if the participant has none; otherwise checks it is identical.
  void SavePlan(const std::string& participant, const std::vector<schedule::PlannedTrial>& plan);
  std::vector<schedule::PlannedTrial> Plan(const std::string& participant) const;
  // 1-based index of the first planned trial without a response, or plan size + 1.
  int FirstUnanswered(const std::string& participant) const;
  long long StartSession(const std::string& participant, const SessionInfo& info);
  // One transaction: the response and its frame timing. Throws if already recorded.
  void RecordTrial(long long session, const TrialRecord& t);
  void SaveAnswers(const std::string& participant,
                   const std::map<std::string, std::string>& answers);
  void Finish(const std::string& participant, long long session);

  std::vector<TrialRecord> Trials() const;
  std::vector<std::string> Participants() const;
  std::map<std::string, std::map<std::string, std::string>> Answers() const;

 private:
  void Exec(const std::string& sql) const;
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace facestudy::store
