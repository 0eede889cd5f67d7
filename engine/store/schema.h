#pragma once
#include "engine/store/sqlite.h"

namespace studyrun::store {

/// Text of schemas/results.sql, embedded at build time.
const char* ResultsSchemaSql();

/// Schema version written to PRAGMA user_version.
inline constexpr int kSchemaVersion = 4;
/// PRAGMA application_id of a studyrun database ("srun"), set from version 2.
inline constexpr int64_t kApplicationId = 0x7372756e;

/// Refuses (StoreError naming the file) a database that is not studyrun's: a
/// file that is not SQLite, or one holding other tables. An empty database is
/// accepted only when `allow_empty` (a run creates its schema in it).
void CheckStudyrunDatabase(Database& db, bool allow_empty);

/// Creates the schema in an empty database, or migrates an older one step by
/// step to kSchemaVersion; refuses a database written by a newer studyrun.
void EnsureSchema(Database& db);

/// Writes the `parameters` and `regimes` tables from the engine's registries
/// (the model-parameter registry and the transient regimes).
void WriteRegistries(Database& db);

}  // namespace studyrun::store
