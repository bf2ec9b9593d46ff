// The session store's part for online studies (study_store.h: SetCell, SetConsented,
// SaveDeviceCheck, OnlineParticipants): table online_participants of schema 9.
#include <sqlite3.h>

#include <algorithm>
#include <map>

#include "runner/store/sqlite_util.h"
#include "runner/store/study_store.h"

namespace facestudy::store {

using sqlite_util::Statement;

namespace {

// The row of `participant` in online_participants, made when absent.
void EnsureOnlineRow(sqlite3* db, const std::string& participant) {
  Statement(db, "INSERT OR IGNORE INTO online_participants (participant) VALUES (?)")
      .Bind(1, participant)
      .Step();
}

// The participants of `db` in the order they joined, with their join, finish and online
// columns.
std::vector<OnlineParticipant> Joined(sqlite3* db) {
  std::vector<OnlineParticipant> out;
  Statement q(db,
              "SELECT p.id, p.created, p.finished, o.cell, o.consented, o.device_checked, "
              "o.device_passed, o.device_check FROM participants p LEFT JOIN "
              "online_participants o ON o.participant = p.id ORDER BY p.created, p.rowid");
  while (q.Step()) {
    OnlineParticipant o;
    o.participant = q.Text(0);
    o.joined = o.last_activity = q.Text(1);
    o.finished = q.Int(2) != 0;
    o.cell = static_cast<int>(q.Int(3));
    o.consented = q.Text(4);
    o.device_checked = q.Text(5);
    o.device_passed = q.Text(5).empty() ? -1 : static_cast<int>(q.Int(6));
    o.device_check = q.Text(7);
    out.push_back(o);
  }
  return out;
}

}  // namespace

void StudyStore::SetCell(const std::string& participant, int cell) {
  EnsureOnlineRow(db_, participant);
  Statement(db_, "UPDATE online_participants SET cell = ? WHERE participant = ?")
      .Bind(1, static_cast<long long>(cell))
      .Bind(2, participant)
      .Step();
}

void StudyStore::SetConsented(const std::string& participant) {
  EnsureOnlineRow(db_, participant);
  Statement(db_,
            "UPDATE online_participants SET consented = datetime('now') WHERE participant = ? "
            "AND consented IS NULL")
      .Bind(1, participant)
      .Step();
}

void StudyStore::SaveDeviceCheck(const std::string& participant, bool passed,
                                 const std::string& findings) {
  EnsureOnlineRow(db_, participant);
  Statement(db_,
            "UPDATE online_participants SET device_checked = datetime('now'), device_passed = ?, "
            "device_check = ? WHERE participant = ?")
      .Bind(1, static_cast<long long>(passed ? 1 : 0))
      .Bind(2, findings)
      .Bind(3, participant)
      .Step();
}

std::vector<OnlineParticipant> StudyStore::OnlineParticipants() const {
  std::vector<OnlineParticipant> out = Joined(db_);
  std::map<std::string, OnlineParticipant*> by_id;
  for (OnlineParticipant& o : out) by_id[o.participant] = &o;
  Statement planned(db_,
                    "SELECT participant, COUNT(*) FROM planned_trials "
                    "GROUP BY participant");
  while (planned.Step())
    if (auto it = by_id.find(planned.Text(0)); it != by_id.end())
      it->second->trials_planned = static_cast<int>(planned.Int(1));
  Statement answered(db_,
                     "SELECT r.participant, COUNT(*), SUM(t.catch_kind <> ''), "
                     "SUM(t.catch_kind <> '' AND r.chose_a = 1), MAX(r.recorded), "
                     "SUM(f.refreshes_shown), SUM(f.refreshes_dropped) FROM responses r JOIN "
                     "planned_trials t ON t.participant = r.participant AND t.trial = r.trial "
                     "LEFT JOIN frame_timing f ON f.participant = r.participant AND f.trial = "
                     "r.trial GROUP BY r.participant");
  while (answered.Step()) {
    auto it = by_id.find(answered.Text(0));
    if (it == by_id.end()) continue;
    OnlineParticipant& o = *it->second;
    o.trials_answered = static_cast<int>(answered.Int(1));
    o.catch_answered = static_cast<int>(answered.Int(2));
    o.catch_right = static_cast<int>(answered.Int(3));
    o.last_activity = std::max(o.last_activity, answered.Text(4));
    o.refreshes_shown = answered.Int(5);
    o.refreshes_dropped = answered.Int(6);
  }
  Statement sessions(db_,
                     "SELECT participant, started, client, measured_refresh_hz FROM sessions "
                     "ORDER BY id");
  while (sessions.Step()) {
    auto it = by_id.find(sessions.Text(0));
    if (it == by_id.end()) continue;
    OnlineParticipant& o = *it->second;
    o.last_activity = std::max(o.last_activity, sessions.Text(1));
    o.client = sessions.Text(2);
    o.measured_refresh_hz = sessions.Double(3);
  }
  for (OnlineParticipant& o : out)
    for (const std::string* t : {&o.consented, &o.device_checked})
      o.last_activity = std::max(o.last_activity, *t);
  return out;
}

}  // namespace facestudy::store
