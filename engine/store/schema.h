#pragma once
#include "engine/store/sqlite.h"

namespace studyrun::store {

/// Text of schemas/results.sql, embedded at build time.
const char* ResultsSchemaSql();

/// Schema version written to PRAGMA user_version.
inline constexpr int kSchemaVersion = 1;

/// Creates the schema in an empty database, or migrates an older one step by
/// step to kSchemaVersion; refuses a database written by a newer studyrun.
void EnsureSchema(Database& db);

}  // namespace studyrun::store
