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

}  // namespace facestudy::store
