#include "engine/store/schema.h"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

namespace studyrun::store {

namespace {

// Version 2: one row per (study, hash), and runs record an interruption. Two runs registering one study at
// once could insert a case twice before; keep the first copy of each (with
// its results), drop the others, and let the index refuse any new duplicate.
const char* UniqueCaseHashSql() {
  return R"SQL(
CREATE TEMP TABLE duplicate_cases AS
  SELECT case_id FROM study_cases
  WHERE case_id NOT IN (SELECT min(case_id) FROM study_cases GROUP BY study, hash);
DELETE FROM whirl_bands WHERE case_id IN duplicate_cases;
DELETE FROM friction_curve_points WHERE case_id IN duplicate_cases;
DELETE FROM synchronous_points WHERE case_id IN duplicate_cases;
DELETE FROM transient_runs WHERE case_id IN duplicate_cases;
DELETE FROM series_points WHERE case_id IN duplicate_cases;
DELETE FROM track_points WHERE case_id IN duplicate_cases;
DELETE FROM case_results WHERE case_id IN duplicate_cases;
DELETE FROM study_cases WHERE case_id IN duplicate_cases;
DROP TABLE duplicate_cases;
CREATE UNIQUE INDEX IF NOT EXISTS study_cases_by_hash ON study_cases (study, hash);
ALTER TABLE runs ADD COLUMN interrupted INTEGER;  -- 1: stopped by a signal before its plan was done
)SQL";
}

// Step i brings a database from user_version i to i + 1. Version 0 is an empty
// file: the first step creates schemas/results.sql. A change to the schema
// appends a step (ALTER TABLE / CREATE ... / data moves), bumps kSchemaVersion
// and updates results.sql for new databases only where a step cannot serve.
struct Migration {
  const char* (*sql)();
};
const std::vector<Migration>& Migrations() {
  static const std::vector<Migration> steps = {{ResultsSchemaSql}, {UniqueCaseHashSql}};
  return steps;
}

std::vector<std::string> TableNames(Database& db) {
  std::vector<std::string> names;
  Statement s(db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
  while (s.Step()) names.push_back(s.Text(0));
  return names;
}

}  // namespace

void CheckStudyrunDatabase(Database& db, bool allow_empty) {
  const int64_t application = db.QueryInt("PRAGMA application_id");  // fails on a file that is not SQLite
  if (application == kApplicationId) return;
  const auto tables = TableNames(db);
  if (application == 0 && tables.empty()) {
    if (allow_empty) return;
    throw StoreError(fmt::format("{}: not a studyrun database (it is empty)", db.path()));
  }
  // Version 1 databases predate application_id: recognise them by their tables.
  auto has = [&](const char* t) { return std::find(tables.begin(), tables.end(), t) != tables.end(); };
  if (application == 0 && db.QueryInt("PRAGMA user_version") == 1 && has("runs") && has("study_cases") &&
      has("case_results"))
    return;
  throw StoreError(fmt::format("{}: not a studyrun database (it holds the table{} {}); studyrun leaves it alone",
                               db.path(), tables.size() == 1 ? "" : "s", fmt::join(tables, ", ")));
}

void EnsureSchema(Database& db) {
  static_assert(kSchemaVersion >= 1);
  if (Migrations().size() != static_cast<size_t>(kSchemaVersion))
    throw std::logic_error("schema migrations and kSchemaVersion disagree");
  const int version = static_cast<int>(db.QueryInt("PRAGMA user_version"));
  if (version > kSchemaVersion)
    throw StoreError(fmt::format("{}: database schema version {} is newer than this studyrun ({}); upgrade studyrun",
                                 db.path(), version, kSchemaVersion));
  if (version == kSchemaVersion) return;
  Transaction txn(db);  // all steps or none
  for (int v = version; v < kSchemaVersion; ++v) db.Exec(Migrations()[static_cast<size_t>(v)].sql());
  db.Exec(fmt::format("PRAGMA user_version = {}", kSchemaVersion));
  db.Exec(fmt::format("PRAGMA application_id = {}", kApplicationId));
  txn.Commit();
}

}  // namespace studyrun::store
