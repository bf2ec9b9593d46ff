#include "runner/store/store_check.h"

#include <string>
#include <vector>

#include "facestudy/common/input_error.h"
#include "runner/store/schema.h"
#include "runner/store/sqlite_util.h"

namespace facestudy::store {

using sqlite_util::Statement;

namespace {

// A value no writer stores: `bad` selects the rows that break the rule, `should` says
// what the column must hold.
struct ValueRule {
  const char* table;
  const char* column;
  const char* bad;
  const char* should;
};

constexpr const char* kBit = "0 or 1";
constexpr const char* kIndex = "a whole number from 1";

const ValueRule kRules[] = {
    {"responses", "chose_a", "typeof(chose_a) <> 'integer' OR chose_a NOT IN (0, 1)", kBit},
    {"responses", "response_left",
     "typeof(response_left) <> 'integer' OR response_left NOT IN (0, 1)", kBit},
    {"responses", "rt_s",
     "typeof(rt_s) NOT IN ('integer', 'real') OR NOT (rt_s BETWEEN 0 AND 1e300)",
     "a reaction time in seconds, 0 or more"},
    {"responses", "trial", "typeof(trial) <> 'integer' OR trial < 1", kIndex},
    {"responses", "participant", "typeof(participant) <> 'text'", "a participant id"},
    {"planned_trials", "trial", "typeof(trial) <> 'integer' OR trial < 1", kIndex},
    {"planned_trials", "block", "typeof(block) <> 'integer' OR block < 1", kIndex},
    {"planned_trials", "a_left", "typeof(a_left) <> 'integer' OR a_left NOT IN (0, 1)", kBit},
    {"planned_trials", "expression", "typeof(expression) <> 'text' OR expression = ''",
     "an expression name"},
    {"question_responses", "question", "typeof(question) <> 'text' OR question = ''",
     "a question id"},
    {"question_responses", "chose_a", "typeof(chose_a) <> 'integer' OR chose_a NOT IN (0, 1)",
     kBit},
    {"question_responses", "response_left",
     "typeof(response_left) <> 'integer' OR response_left NOT IN (0, 1)", kBit},
    {"question_responses", "rt_s",
     "typeof(rt_s) NOT IN ('integer', 'real') OR NOT (rt_s BETWEEN 0 AND 1e300)",
     "a reaction time in seconds, 0 or more"},
};

bool HasTable(sqlite3* db, const char* name) {
  Statement has(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
  has.Bind(1, std::string(name));
  return has.Step();
}

// The first table of `tables` missing or lacking a column, as CheckStoredTables says.
void CheckTables(sqlite3* db, const std::string& path, const std::vector<StoredTable>& tables) {
  for (const StoredTable& t : tables) {
    const std::string place = std::string("table ") + t.name;
    if (!HasTable(db, t.name))
      throw InputError(path, 0, "is missing: the database is damaged" + std::string(kRestoreHint),
                       place);
    const std::string sql = std::string("SELECT ") + t.columns + " FROM " + t.name + " LIMIT 0";
    sqlite3_stmt* s = nullptr;
    const int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr);
    const std::string why = rc == SQLITE_OK ? "" : sqlite3_errmsg(db);
    sqlite3_finalize(s);
    if (rc != SQLITE_OK)
      throw InputError(
          path, 0,
          "lacks a column of its schema (" + why + "): the database is damaged" + kRestoreHint,
          place);
  }
}

std::string RowPlace(const char* table, const Statement& row) {
  return std::string("table ") + table + ", row " + row.Text(0) + " (participant " + row.Text(1) +
         ", trial " + row.Text(2) + ")";
}

}  // namespace

void CheckStoredTables(sqlite3* db, const std::string& path, long long version) {
  CheckTables(db, path, StoredTables());
  std::vector<StoredTable> added;
  for (const AddedTable& a : AddedTables())
    if (version >= a.since) added.push_back(a.table);
  CheckTables(db, path, added);
}

void CheckStoredRows(sqlite3* db, const std::string& path) {
  for (const ValueRule& r : kRules) {
    if (!HasTable(db, r.table)) continue;  // a table of a later version than the file's
    const std::string sql = std::string("SELECT rowid, quote(participant), quote(trial), quote(") +
                            r.column + ") FROM " + r.table + " WHERE " + r.bad + " LIMIT 1";
    Statement row(db, sql.c_str());
    if (row.Step())
      throw InputError(path, 0,
                       std::string(r.column) + " is " + row.Text(3) + ", not " + r.should +
                           ": the database is damaged" + kRestoreHint,
                       RowPlace(r.table, row));
  }
  Statement orphan(db,
                   "SELECT r.rowid, quote(r.participant), quote(r.trial) FROM responses r WHERE "
                   "NOT EXISTS (SELECT 1 FROM planned_trials p WHERE p.participant = "
                   "r.participant AND p.trial = r.trial) LIMIT 1");
  if (orphan.Step())
    throw InputError(path, 0,
                     "answers a trial that is not planned (planned_trials has no such row): the "
                     "database is damaged" +
                         std::string(kRestoreHint),
                     RowPlace("responses", orphan));
  if (!HasTable(db, "question_responses")) return;
  Statement unanswered(db,
                       "SELECT q.rowid, quote(q.participant), quote(q.trial) FROM "
                       "question_responses q WHERE NOT EXISTS (SELECT 1 FROM responses r WHERE "
                       "r.participant = q.participant AND r.trial = q.trial) LIMIT 1");
  if (unanswered.Step())
    throw InputError(path, 0,
                     "answers a further question of a trial that has no response (responses "
                     "has no such row): the database is damaged" +
                         std::string(kRestoreHint),
                     RowPlace("question_responses", unanswered));
}

}  // namespace facestudy::store
