#include "runner/store/study_store.h"

#include <sqlite3.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "runner/store/rating_rows.h"
#include "runner/store/schema.h"
#include "runner/store/sqlite_util.h"

namespace facestudy::store {

using sqlite_util::Fail;
using sqlite_util::Statement;
using sqlite_util::Transaction;

StudyStore::~StudyStore() {
  sqlite3_close(db_);
}

void StudyStore::Exec(const std::string& sql) const {
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) Fail(db_);
}

void StudyStore::SetStudyValue(const std::string& k, const std::string& v) {
  Statement(db_,
            "INSERT INTO study (key, value) VALUES (?, ?) ON CONFLICT(key) DO UPDATE SET value = "
            "excluded.value")
      .Bind(1, k)
      .Bind(2, v)
      .Step();
}

std::string StudyStore::StudyValue(const std::string& k) const {
  Statement s(db_, "SELECT value FROM study WHERE key = ?");
  s.Bind(1, k);
  return s.Step() ? s.Text(0) : "";
}

bool StudyStore::HasParticipant(const std::string& id) const {
  Statement s(db_, "SELECT 1 FROM participants WHERE id = ?");
  s.Bind(1, id);
  return s.Step();
}

bool StudyStore::IsFinished(const std::string& id) const {
  Statement s(db_, "SELECT finished FROM participants WHERE id = ?");
  s.Bind(1, id);
  return s.Step() && s.Int(0) != 0;
}

void StudyStore::SavePlan(const std::string& participant,
                          const std::vector<schedule::PlannedTrial>& plan) {
  CheckId(participant, "participant id", path_);  // whoever writes: run, simulate, serve
  if (HasParticipant(participant)) {
    std::vector<schedule::PlannedTrial> old;
    for (const auto& t : Plan(participant))
      if (t.repeat_of == 0) old.push_back(t);
    bool same = old.size() == plan.size();
    for (size_t i = 0; same && i < plan.size(); ++i)
      same = old[i].expression == plan[i].expression && old[i].a_left == plan[i].a_left &&
             old[i].block == plan[i].block && old[i].condition_a == plan[i].condition_a &&
             old[i].condition_b == plan[i].condition_b && old[i].catch_kind == plan[i].catch_kind;
    if (!same)
      throw InputError(path_, 0,
                       "participant " + participant +
                           " has another trial list in this study (protocol changed?)");
    return;
  }
  Transaction tx(db_);
  {
    Statement(db_, "INSERT INTO participants (id) VALUES (?)").Bind(1, participant).Step();
    for (const auto& t : plan)
      Statement(db_,
                "INSERT INTO planned_trials (participant, trial, block, expression, a_left, "
                "condition_a, condition_b, catch_kind) VALUES (?, ?, ?, ?, ?, ?, ?, ?)")
          .Bind(1, participant)
          .Bind(2, static_cast<long long>(t.index))
          .Bind(3, static_cast<long long>(t.block))
          .Bind(4, t.expression)
          .Bind(5, static_cast<long long>(t.a_left))
          .Bind(6, t.condition_a)
          .Bind(7, t.condition_b)
          .Bind(8, t.catch_kind)
          .Step();
  }
  tx.Commit();
}

std::vector<schedule::PlannedTrial> StudyStore::Plan(const std::string& participant) const {
  Statement s(db_,
              "SELECT trial, block, expression, a_left, COALESCE(repeat_of, 0), condition_a, "
              "condition_b, catch_kind FROM planned_trials WHERE participant = ? ORDER BY trial");
  s.Bind(1, participant);
  std::vector<schedule::PlannedTrial> out;
  while (s.Step()) {
    schedule::PlannedTrial t;
    t.index = static_cast<int>(s.Int(0)), t.block = static_cast<int>(s.Int(1));
    t.expression = s.Text(2), t.a_left = s.Int(3) != 0, t.repeat_of = static_cast<int>(s.Int(4));
    t.condition_a = s.Text(5), t.condition_b = s.Text(6), t.catch_kind = s.Text(7);
    out.push_back(t);
  }
  return out;
}

long long StudyStore::StartSession(const std::string& participant, const SessionInfo& i) {
  Statement st(
      db_,
      "INSERT INTO sessions (participant, machine, driver, measured_refresh_hz, timing_mode, "
      "program_version, timestamp_source, pair_width_deg, scheduling, back_buffer, timing_policy, "
      "client, audio) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  st.Bind(1, participant)
      .Bind(2, i.machine)
      .Bind(3, i.driver)
      .Bind(4, i.measured_refresh_hz)
      .Bind(5, i.timing_mode)
      .Bind(6, i.program_version)
      .Bind(7, i.timestamp_source)
      .Bind(8, i.pair_width_deg)
      .Bind(9, i.scheduling)
      .Bind(10, i.back_buffer)
      .Bind(11, i.timing_policy);
  if (!i.client.empty()) st.Bind(12, i.client);  // NULL for the lab presenter
  if (!i.audio.empty()) st.Bind(13, i.audio);    // NULL for a session without sound
  st.Step();
  return sqlite3_last_insert_rowid(db_);
}

void StudyStore::RecordTrial(long long session, const TrialRecord& t,
                             const std::optional<schedule::PlannedTrial>& repeat) {
  Transaction tx(db_);
  {
    Statement(db_,
              "INSERT INTO responses (participant, trial, session, response_left, chose_a, rt_s) "
              "VALUES (?, ?, ?, ?, ?, ?)")
        .Bind(1, t.participant)
        .Bind(2, static_cast<long long>(t.trial))
        .Bind(3, session)
        .Bind(4, static_cast<long long>(t.response_left))
        .Bind(5, static_cast<long long>(t.chose_a))
        .Bind(6, t.rt_s)
        .Step();
    Statement timing(
        db_,
        "INSERT INTO frame_timing (participant, trial, refreshes_shown, refreshes_dropped, "
        "work_ms_median, work_ms_max, interval_ms_max, decoder_underruns, "
        "work_ms_median_new_frame, focus_lost, audio_offset_ms) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, "
        "?, ?)");
    timing.Bind(1, t.participant)
        .Bind(2, static_cast<long long>(t.trial))
        .Bind(3, static_cast<long long>(t.refreshes_shown))
        .Bind(4, static_cast<long long>(t.refreshes_dropped))
        .Bind(5, t.timing.work_ms_median)
        .Bind(6, t.timing.work_ms_max)
        .Bind(7, t.timing.interval_ms_max)
        .Bind(8, static_cast<long long>(t.timing.decoder_underruns))
        .Bind(9, t.timing.work_ms_median_new_frame);
    if (t.focus_lost >= 0) timing.Bind(10, static_cast<long long>(t.focus_lost));
    if (std::isfinite(t.timing.audio_offset_ms)) timing.Bind(11, t.timing.audio_offset_ms);
    timing.Step();
    for (const QuestionResponse& q : t.further)
      Statement(db_,
                "INSERT INTO question_responses (participant, trial, question, response_left, "
                "chose_a, rt_s) VALUES (?, ?, ?, ?, ?, ?)")
          .Bind(1, t.participant)
          .Bind(2, static_cast<long long>(t.trial))
          .Bind(3, q.question)
          .Bind(4, static_cast<long long>(q.response_left))
          .Bind(5, static_cast<long long>(q.chose_a))
          .Bind(6, q.rt_s)
          .Step();
    InsertRatings(db_, t);
    if (repeat && repeat->index <= t.trial)
      throw std::logic_error("store: a repeat must come after the trial it repeats");
    if (repeat) {
      // Make room at the repeat's place; later trials are all unanswered. Two steps keep
      // the primary key unique while it moves.
      Statement(
          db_,
          "UPDATE planned_trials SET trial = -(trial + 1) WHERE participant = ? AND trial >= ?")
          .Bind(1, t.participant)
          .Bind(2, static_cast<long long>(repeat->index))
          .Step();
      Statement(db_, "UPDATE planned_trials SET trial = -trial WHERE participant = ? AND trial < 0")
          .Bind(1, t.participant)
          .Step();
      Statement(db_,
                "INSERT INTO planned_trials (participant, trial, block, expression, a_left, "
                "repeat_of, condition_a, condition_b, catch_kind) VALUES (?, ?, ?, ?, ?, ?, ?, ?, "
                "?)")
          .Bind(1, t.participant)
          .Bind(2, static_cast<long long>(repeat->index))
          .Bind(3, static_cast<long long>(repeat->block))
          .Bind(4, repeat->expression)
          .Bind(5, static_cast<long long>(repeat->a_left))
          .Bind(6, static_cast<long long>(repeat->repeat_of))
          .Bind(7, repeat->condition_a)
          .Bind(8, repeat->condition_b)
          .Bind(9, repeat->catch_kind)
          .Step();
    }
  }
  tx.Commit();
}

std::string StudyStore::SessionParticipant(long long session) const {
  Statement q(db_, "SELECT participant FROM sessions WHERE id = ?");
  q.Bind(1, session);
  return q.Step() ? q.Text(0) : std::string();
}

void StudyStore::SetExternalId(const std::string& participant, const std::string& external_id) {
  Statement(db_, "UPDATE participants SET external_id = ? WHERE id = ?")
      .Bind(1, external_id)
      .Bind(2, participant)
      .Step();
}

long long StudyStore::ResponseCount() const {
  Statement q(db_, "SELECT COUNT(*) FROM responses");
  q.Step();
  return q.Int(0);
}

int StudyStore::SessionCount(const std::string& participant) const {
  Statement q(db_, "SELECT COUNT(*) FROM sessions WHERE participant = ?");
  q.Bind(1, participant);
  q.Step();
  return static_cast<int>(q.Int(0));
}

std::map<int, bool> StudyStore::Answers(const std::string& participant) const {
  Statement q(db_, "SELECT trial, response_left FROM responses WHERE participant = ?");
  q.Bind(1, participant);
  std::map<int, bool> out;
  while (q.Step()) out[static_cast<int>(q.Int(0))] = q.Int(1) != 0;
  return out;
}

void StudyStore::SaveAnswers(const std::string& participant,
                             const std::map<std::string, std::string>& answers) {
  Transaction tx(db_);
  for (const auto& [k, v] : answers)
    Statement(db_, "INSERT OR REPLACE INTO answers VALUES (?, ?, ?)")
        .Bind(1, participant)
        .Bind(2, k)
        .Bind(3, v)
        .Step();
  tx.Commit();
}

void StudyStore::Finish(const std::string& participant, long long session) {
  Transaction tx(db_);
  Statement(db_, "UPDATE participants SET finished = 1 WHERE id = ?").Bind(1, participant).Step();
  Statement(db_, "UPDATE sessions SET ended = datetime('now') WHERE id = ?")
      .Bind(1, session)
      .Step();
  tx.Commit();
}

std::vector<TrialRecord> StudyStore::Trials(bool include_superseded) const {
  // A trial is superseded when a later planned trial repeats the same original (or it).
  Statement s(
      db_,
      "SELECT p.participant, p.expression, p.block, p.trial, p.a_left, r.response_left, "
      "r.chose_a, r.rt_s, COALESCE(f.refreshes_shown, 0), COALESCE(f.refreshes_dropped, 0), "
      "COALESCE(f.work_ms_median, 0), COALESCE(f.work_ms_max, 0), "
      "COALESCE(f.interval_ms_max, 0), COALESCE(f.decoder_underruns, 0), "
      "COALESCE(f.work_ms_median_new_frame, 0), "
      "COALESCE(p.repeat_of, 0), EXISTS (SELECT 1 FROM planned_trials q WHERE "
      "q.participant = p.participant AND q.trial > p.trial AND q.repeat_of = "
      "COALESCE(p.repeat_of, p.trial)), p.condition_a, p.condition_b, "
      "COALESCE(f.focus_lost, -1), r.session, p.catch_kind, f.audio_offset_ms "
      "FROM planned_trials p "
      "JOIN responses r ON r.participant = p.participant AND r.trial = p.trial "
      "LEFT JOIN frame_timing f ON f.participant = p.participant AND f.trial = p.trial "
      "ORDER BY p.participant, p.trial");
  // The further answers of every trial, in the order they were recorded.
  std::map<std::pair<std::string, int>, std::vector<QuestionResponse>> further;
  Statement q(db_,
              "SELECT participant, trial, question, response_left, chose_a, rt_s FROM "
              "question_responses ORDER BY rowid");
  while (q.Step())
    further[{q.Text(0), static_cast<int>(q.Int(1))}].push_back(
        {q.Text(2), q.Int(3) != 0, static_cast<int>(q.Int(4)), q.Double(5)});
  const auto ratings = ReadRatingRows(db_);
  std::vector<TrialRecord> out;
  while (s.Step()) {
    TrialRecord t{s.Text(0),
                  s.Text(1),
                  static_cast<int>(s.Int(2)),
                  static_cast<int>(s.Int(3)),
                  s.Int(4) != 0,
                  s.Int(5) != 0,
                  static_cast<int>(s.Int(6)),
                  s.Double(7),
                  static_cast<int>(s.Int(8)),
                  static_cast<int>(s.Int(9))};
    t.timing = {s.Double(10), s.Double(11),     s.Double(12), static_cast<int>(s.Int(13)),
                s.Double(14), s.DoubleOrNan(22)};
    t.repeat_of = static_cast<int>(s.Int(15));
    t.superseded = s.Int(16) != 0;
    t.condition_a = s.Text(17), t.condition_b = s.Text(18);
    t.focus_lost = static_cast<int>(s.Int(19)), t.session = s.Int(20);
    t.catch_kind = s.Text(21);
    if (const auto f = further.find({t.participant, t.trial}); f != further.end())
      t.further = f->second;
    if (const auto r = ratings.find({t.participant, t.trial}); r != ratings.end())
      t.ratings = r->second.ratings, t.plays = r->second.plays, t.watched = r->second.watched;
    if (include_superseded || !t.superseded) out.push_back(t);
  }
  return out;
}

std::vector<std::string> StudyStore::Participants() const {
  Statement s(db_, "SELECT id FROM participants ORDER BY id");
  std::vector<std::string> out;
  while (s.Step()) out.push_back(s.Text(0));
  return out;
}

std::vector<StoredSession> StudyStore::Sessions() const {
  Statement s(db_,
              "SELECT id, participant, COALESCE(machine, ''), COALESCE(driver, ''), "
              "COALESCE(timing_mode, ''), COALESCE(program_version, ''), "
              "COALESCE(measured_refresh_hz, 0), COALESCE(timestamp_source, ''), "
              "COALESCE(pair_width_deg, 0), COALESCE(scheduling, ''), "
              "COALESCE(back_buffer, ''), COALESCE(timing_policy, ''), COALESCE(client, ''), "
              "COALESCE(audio, '') "
              "FROM sessions ORDER BY participant, id");
  std::vector<StoredSession> out;
  while (s.Step()) {
    StoredSession x{s.Int(0), s.Text(1), {}};
    x.info = {s.Text(2),   s.Text(3), s.Text(4),  s.Text(5),  s.Double(6), s.Text(7),
              s.Double(8), s.Text(9), s.Text(10), s.Text(11), s.Text(12),  s.Text(13)};
    out.push_back(x);
  }
  return out;
}

std::map<std::string, std::map<std::string, std::string>> StudyStore::Answers() const {
  Statement s(db_, "SELECT participant, item, value FROM answers");
  std::map<std::string, std::map<std::string, std::string>> out;
  while (s.Step()) out[s.Text(0)][s.Text(1)] = s.Text(2);
  return out;
}

}  // namespace facestudy::store
