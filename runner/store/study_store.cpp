#include "runner/store/study_store.h"

#include <sqlite3.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "runner/store/schema.h"

namespace facestudy::store {

namespace {

// A failure of SQLite on `db`. What the user's file or disk causes (locked, corrupt, not
// a database, full, read-only, an I/O error) is an InputError naming the database; the
// rest is a program error, still with the database's name.
[[noreturn]] void Fail(sqlite3* db, const std::string& context = {}) {
  const char* name = db ? sqlite3_db_filename(db, "main") : nullptr;
  const std::string path = name && *name ? name : "study.sqlite";
  const std::string msg = std::string("sqlite: ") + (db ? sqlite3_errmsg(db) : "out of memory");
  switch (db ? sqlite3_errcode(db) & 0xff : SQLITE_NOMEM) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
    case SQLITE_FULL:
    case SQLITE_IOERR:
    case SQLITE_READONLY:
    case SQLITE_CANTOPEN:
    case SQLITE_PERM:
      throw InputError(path, 0, msg);
    default:
      throw std::runtime_error(path + ": " + msg + context);
  }
}

// A write transaction (BEGIN IMMEDIATE) that rolls back unless committed.
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) {
    if (sqlite3_exec(db_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr) != SQLITE_OK) Fail(db_);
  }
  ~Transaction() {
    // A failed statement may already have ended the transaction (SQLITE_FULL does).
    if (!committed_ && !sqlite3_get_autocommit(db_))
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void Commit() {
    if (sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr) != SQLITE_OK) Fail(db_);
    committed_ = true;
  }

 private:
  sqlite3* db_;
  bool committed_ = false;
};

// A prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK)
      Fail(db, std::string(" in ") + sql);
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement& Bind(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.c_str(), -1, SQLITE_TRANSIENT);
    return *this;
  }
  Statement& Bind(int i, long long v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Statement& Bind(int i, double v) {
    sqlite3_bind_double(s_, i, v);
    return *this;
  }
  bool Step() {
    const int r = sqlite3_step(s_);
    if (r == SQLITE_ROW) return true;
    if (r == SQLITE_DONE) return false;
    Fail(db_);
  }
  long long Int(int c) const { return sqlite3_column_int64(s_, c); }
  double Double(int c) const { return sqlite3_column_double(s_, c); }
  std::string Text(int c) const {
    const unsigned char* t = sqlite3_column_text(s_, c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};

}  // namespace

namespace {

namespace fs = std::filesystem;

// The first 16 bytes of every SQLite 3 database.
void CheckHeader(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path, 0, "cannot be opened for reading");
  char head[16] = {};
  const size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  if (n < sizeof head || std::memcmp(head, "SQLite format 3", 16) != 0)
    throw InputError(path, 0, "is not a database (no SQLite 3 header): not a study.sqlite");
}

std::string UriPath(const std::string& path) {
  std::string uri = "file:";
  for (const char c : fs::absolute(path).string()) {
    if (c == '%' || c == '?' || c == '#') {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", static_cast<unsigned char>(c));
      uri += buf;
    } else {
      uri.push_back(c);
    }
  }
  return uri;
}

constexpr const char* kRestoreHint =
    "; restore study.sqlite from a copy (or recover what is left with sqlite3's .recover); "
    "nothing was written";

}  // namespace

StudyStore::StudyStore(const fs::path& dir, Access access) {
  path_ = (dir / "study.sqlite").string();
  try {
    if (access == Access::kRead)
      OpenForReading();
    else
      OpenForWriting(dir);
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

long long StudyStore::CheckedVersion() const {
  {
    Statement q(db_, "PRAGMA quick_check");
    std::string first;
    if (q.Step()) first = q.Text(0);
    if (first != "ok")
      throw InputError(path_, 0, "is damaged (PRAGMA quick_check: " + first + ")" + kRestoreHint);
  }
  Statement t(db_, "SELECT count(*) FROM sqlite_master WHERE type = 'table'");
  t.Step();
  const long long tables = t.Int(0);
  Statement has(db_,
                "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'schema_version'");
  if (!has.Step()) {
    if (tables > 0)
      throw InputError(path_, 0,
                       "is an SQLite database of another program (no facestudy schema_version "
                       "table); nothing was written");
    return 0;
  }
  Statement v(db_, "SELECT version FROM schema_version");
  if (!v.Step())
    throw InputError(path_, 0, "has an empty schema_version table" + std::string(kRestoreHint));
  const long long version = v.Int(0);
  if (version > kSchemaVersion || version < 1)
    throw InputError(path_, 0,
                     "has schema version " + std::to_string(version) +
                         ", not one this program knows (1 to " + std::to_string(kSchemaVersion) +
                         ")");
  return version;
}

void StudyStore::OpenForWriting(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(path_, ec) && fs::file_size(path_, ec) > 0) CheckHeader(path_);
  fs::create_directories(dir, ec);
  if (sqlite3_open(path_.c_str(), &db_) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    throw InputError(path_, 0, "cannot be opened: " + msg);
  }
  sqlite3_busy_timeout(db_, 5000);
  const long long version = CheckedVersion();  // before the first write
  Exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL; PRAGMA foreign_keys=ON;");
  Transaction tx(db_);
  Exec(SchemaSql());  // CREATE TABLE IF NOT EXISTS: what an older version lacked, then:
  if (version == 0)
    Statement(db_, "INSERT INTO schema_version VALUES (?)")
        .Bind(1, static_cast<long long>(kSchemaVersion))
        .Step();
  for (const SchemaMigration& m : SchemaMigrations())
    if (version > 0 && version < m.to_version) Exec(m.sql);
  tx.Commit();
}

void StudyStore::OpenForReading() {
  std::error_code ec;
  if (!fs::exists(path_, ec)) throw InputError(path_, 0, "does not exist");
  if (fs::file_size(path_, ec) == 0)
    throw InputError(path_, 0, "is empty (0 bytes): no study has been stored in it");
  CheckHeader(path_);
  // Without a -wal file (no session writing, every transaction in the main file) the file
  // is read as immutable: no -shm or -wal is created, and read-only media work. With one
  // (a session running, or killed), it is read through its log, which needs the -shm.
  const int flags = SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
  const bool wal = fs::exists(path_ + "-wal", ec);
  const std::string uri = UriPath(path_) + (wal ? "?mode=ro" : "?immutable=1");
  if (sqlite3_open_v2(uri.c_str(), &db_, flags, nullptr) != SQLITE_OK ||
      sqlite3_exec(db_, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) !=
          SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    if (wal)
      throw InputError(path_, 0,
                       "cannot be read with its write-ahead log (study.sqlite-wal): " + msg +
                           "; on read-only media, copy the study folder to writable storage");
    throw InputError(path_, 0, "cannot be opened: " + msg);
  }
  sqlite3_busy_timeout(db_, 5000);
  const long long version = CheckedVersion();
  if (version == 0)
    throw InputError(path_, 0, "has no facestudy tables: no study was stored in it");
  if (version == kSchemaVersion) return;
  // An older schema: upgraded in a copy in memory, so the file stays as it is.
  sqlite3* mem = nullptr;
  if (sqlite3_open(":memory:", &mem) != SQLITE_OK) Fail(mem);
  sqlite3_backup* b = sqlite3_backup_init(mem, "main", db_, "main");
  const int rc = b ? sqlite3_backup_step(b, -1) : SQLITE_ERROR;
  sqlite3_backup_finish(b);
  sqlite3_close(db_);
  db_ = mem;
  if (rc != SQLITE_DONE) Fail(db_);
  Exec(SchemaSql());
  for (const SchemaMigration& m : SchemaMigrations())
    if (version < m.to_version) Exec(m.sql);
}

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
             old[i].block == plan[i].block;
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
                "INSERT INTO planned_trials (participant, trial, block, expression, a_left) "
                "VALUES (?, ?, ?, ?, ?)")
          .Bind(1, participant)
          .Bind(2, static_cast<long long>(t.index))
          .Bind(3, static_cast<long long>(t.block))
          .Bind(4, t.expression)
          .Bind(5, static_cast<long long>(t.a_left))
          .Step();
  }
  tx.Commit();
}

std::vector<schedule::PlannedTrial> StudyStore::Plan(const std::string& participant) const {
  Statement s(db_,
              "SELECT trial, block, expression, a_left, COALESCE(repeat_of, 0) FROM planned_trials "
              "WHERE participant = ? ORDER BY trial");
  s.Bind(1, participant);
  std::vector<schedule::PlannedTrial> out;
  while (s.Step())
    out.push_back({static_cast<int>(s.Int(0)), static_cast<int>(s.Int(1)), s.Text(2), s.Int(3) != 0,
                   static_cast<int>(s.Int(4))});
  return out;
}

int StudyStore::FirstUnanswered(const std::string& participant) const {
  Statement c(db_, "SELECT COUNT(*) FROM planned_trials WHERE participant = ?");
  c.Bind(1, participant);
  c.Step();
  const long long total = c.Int(0);
  Statement m(db_,
              "SELECT COALESCE(MIN(p.trial), ?) FROM planned_trials p LEFT JOIN responses r ON "
              "r.participant = p.participant "
              "AND r.trial = p.trial WHERE p.participant = ? AND r.trial IS NULL");
  m.Bind(1, total + 1).Bind(2, participant);
  m.Step();
  return static_cast<int>(m.Int(0));
}

long long StudyStore::StartSession(const std::string& participant, const SessionInfo& i) {
  Statement(
      db_,
      "INSERT INTO sessions (participant, machine, driver, measured_refresh_hz, timing_mode, "
      "program_version, timestamp_source, pair_width_deg, scheduling, back_buffer, timing_policy) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .Bind(1, participant)
      .Bind(2, i.machine)
      .Bind(3, i.driver)
      .Bind(4, i.measured_refresh_hz)
      .Bind(5, i.timing_mode)
      .Bind(6, i.program_version)
      .Bind(7, i.timestamp_source)
      .Bind(8, i.pair_width_deg)
      .Bind(9, i.scheduling)
      .Bind(10, i.back_buffer)
      .Bind(11, i.timing_policy)
      .Step();
  return sqlite3_last_insert_rowid(db_);
}

void StudyStore::RecordTrial(long long session, const TrialRecord& t, bool repeat) {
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
    Statement(db_,
              "INSERT INTO frame_timing (participant, trial, refreshes_shown, refreshes_dropped, "
              "work_ms_median, work_ms_max, interval_ms_max, decoder_underruns, "
              "work_ms_median_new_frame) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)")
        .Bind(1, t.participant)
        .Bind(2, static_cast<long long>(t.trial))
        .Bind(3, static_cast<long long>(t.refreshes_shown))
        .Bind(4, static_cast<long long>(t.refreshes_dropped))
        .Bind(5, t.timing.work_ms_median)
        .Bind(6, t.timing.work_ms_max)
        .Bind(7, t.timing.interval_ms_max)
        .Bind(8, static_cast<long long>(t.timing.decoder_underruns))
        .Bind(9, t.timing.work_ms_median_new_frame)
        .Step();
    if (repeat) {
      // The planned trial (the source of what is repeated) and its block's last trial.
      Statement p(db_,
                  "SELECT p.block, p.expression, p.a_left, (SELECT MAX(q.trial) FROM "
                  "planned_trials q WHERE q.participant = p.participant AND q.block = p.block) "
                  "FROM planned_trials p WHERE p.participant = ? AND p.trial = ?");
      p.Bind(1, t.participant).Bind(2, static_cast<long long>(t.trial));
      if (!p.Step()) throw std::runtime_error("sqlite: trial to repeat is not planned");
      const long long end = p.Int(3);
      // Make room after the block's last trial; later trials are all unanswered. Two
      // steps keep the primary key unique while it moves.
      Statement(
          db_, "UPDATE planned_trials SET trial = -(trial + 1) WHERE participant = ? AND trial > ?")
          .Bind(1, t.participant)
          .Bind(2, end)
          .Step();
      Statement(db_, "UPDATE planned_trials SET trial = -trial WHERE participant = ? AND trial < 0")
          .Bind(1, t.participant)
          .Step();
      const int original = t.repeat_of > 0 ? t.repeat_of : t.trial;
      Statement(db_,
                "INSERT INTO planned_trials (participant, trial, block, expression, a_left, "
                "repeat_of) VALUES (?, ?, ?, ?, ?, ?)")
          .Bind(1, t.participant)
          .Bind(2, end + 1)
          .Bind(3, p.Int(0))
          .Bind(4, p.Text(1))
          .Bind(5, p.Int(2))
          .Bind(6, static_cast<long long>(original))
          .Step();
    }
  }
  tx.Commit();
}

int StudyStore::RepeatCount(const std::string& participant, int trial) const {
  Statement o(db_,
              "SELECT COALESCE(repeat_of, trial) FROM planned_trials WHERE participant = ? AND "
              "trial = ?");
  o.Bind(1, participant).Bind(2, static_cast<long long>(trial));
  if (!o.Step()) return 0;
  const long long original = o.Int(0);
  Statement c(db_, "SELECT COUNT(*) FROM planned_trials WHERE participant = ? AND repeat_of = ?");
  c.Bind(1, participant).Bind(2, original);
  c.Step();
  return static_cast<int>(c.Int(0));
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
      "COALESCE(p.repeat_of, p.trial)) FROM planned_trials p "
      "JOIN responses r ON r.participant = p.participant AND r.trial = p.trial "
      "LEFT JOIN frame_timing f ON f.participant = p.participant AND f.trial = p.trial "
      "ORDER BY p.participant, p.trial");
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
    t.timing = {s.Double(10), s.Double(11), s.Double(12), static_cast<int>(s.Int(13)),
                s.Double(14)};
    t.repeat_of = static_cast<int>(s.Int(15));
    t.superseded = s.Int(16) != 0;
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

std::map<std::string, std::map<std::string, std::string>> StudyStore::Answers() const {
  Statement s(db_, "SELECT participant, item, value FROM answers");
  std::map<std::string, std::map<std::string, std::string>> out;
  while (s.Step()) out[s.Text(0)][s.Text(1)] = s.Text(2);
  return out;
}

}  // namespace facestudy::store
