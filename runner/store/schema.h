#pragma once
// The session store's SQLite schema and its migrations: the one place that says which
// tables and columns a study.sqlite has at each schema version.

#include <vector>

namespace facestudy::store {

// CREATE TABLE IF NOT EXISTS for every table at the current version (kSchemaVersion).
const char* SchemaSql();

// One step up: run on a database of version to_version - 1, it leaves one of to_version.
struct SchemaMigration {
  int to_version;
  const char* sql;
};

// Every step from version 1 up to kSchemaVersion, in order.
const std::vector<SchemaMigration>& SchemaMigrations();

// A table every schema version has, with the columns it has had since version 1 (a
// comma-separated list; columns later renamed are left out).
struct StoredTable {
  const char* name;
  const char* columns;
};

// Every table of every version: a study.sqlite without one of them is damaged.
const std::vector<StoredTable>& StoredTables();

// A table a later version added: a study.sqlite of version `since` or later without it is
// damaged; an older one gains it when migrated (its rows are then checked too).
struct AddedTable {
  StoredTable table;
  int since;
};

// Every table added after version 1, in the order the versions added them.
const std::vector<AddedTable>& AddedTables();

}  // namespace facestudy::store
