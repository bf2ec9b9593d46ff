// Opening the session store: the checks before anything is written, read-only and
// immutable opening for readers, schema creation and migration for writers.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "facestudy/common/input_error.h"
#include "facestudy/common/regular_file.h"
#include "runner/store/schema.h"
#include "runner/store/sqlite_util.h"
#include "runner/store/store_check.h"
#include "runner/store/study_store.h"

namespace facestudy::store {

using sqlite_util::Fail;
using sqlite_util::Statement;
using sqlite_util::Transaction;

namespace {

namespace fs = std::filesystem;

// The first 16 bytes of every SQLite 3 database.
void CheckHeader(const std::string& path) {
  RequireRegularFile(path);  // a folder or a named pipe, before fopen (which would block)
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

}  // namespace

StudyStore::StudyStore(const fs::path& dir, Access access) {
  path_ = (dir / "study.sqlite").string();
  if (std::error_code ec; fs::is_regular_file(dir, ec))
    throw InputError(dir.string(), 0, std::string(kStudyIsAFolder));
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
  CheckStoredTables(db_, path_, version);
  CheckStoredRows(db_, path_);
  return version;
}

void StudyStore::OpenForWriting(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(path_, ec)) RequireRegularFile(path_);
  if (fs::exists(path_, ec) && fs::file_size(path_, ec) > 0) CheckHeader(path_);
  fs::create_directories(dir, ec);
  // A new database is its owner's alone (0600); SQLite gives its -wal and -shm the same.
  if (const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600); fd >= 0)
    ::close(fd);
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
  RequireRegularFile(path_);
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

}  // namespace facestudy::store
