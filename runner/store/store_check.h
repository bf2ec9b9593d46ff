#pragma once
// The checks of a stored study's tables and rows, run when the store is opened (for
// readers and writers alike) before anything is read or written: a study.sqlite whose
// tables or values no facestudy writer leaves is refused as damaged, never read as data
// nor repaired quietly. Internal to runner/store.

#include <string>

struct sqlite3;

namespace facestudy::store {

// What every refusal of a damaged study.sqlite ends with.
inline constexpr const char* kRestoreHint =
    "; restore study.sqlite from a copy (or recover what is left with sqlite3's .recover); "
    "nothing was written";

// Every table of StoredTables() with its columns, and those of AddedTables() that schema
// `version` (the file's) has. Throws InputError(path, 0, problem, "table <name>") for the
// first table missing or lacking a column.
void CheckStoredTables(sqlite3* db, const std::string& path, long long version);

// Every response and planned trial: chose_a and response_left 0 or 1, rt_s a number of
// seconds >= 0 (and finite), trial and block whole numbers from 1, a_left 0 or 1, an
// expression name; every response to a planned trial; and where the file has
// question_responses (schema 7), each further answer's question id, chose_a and
// response_left 0 or 1, rt_s as above, and a response of its trial. Throws
// InputError(path, 0, problem, "table <name>, row <rowid> (participant .., trial ..)") for
// the first row that breaks one. Needs CheckStoredTables first.
void CheckStoredRows(sqlite3* db, const std::string& path);

}  // namespace facestudy::store
