#include "engine/store/schema.h"

#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace studyrun::store {

namespace {

// Step i brings a database from user_version i to i + 1. Version 0 is an empty
// file: the first step creates schemas/results.sql. A change to the schema
// appends a step (ALTER TABLE / CREATE ... / data moves), bumps kSchemaVersion
// and updates results.sql for new databases.
struct Migration {
  const char* (*sql)();
};
const std::vector<Migration>& Migrations() {
  static const std::vector<Migration> steps = {{ResultsSchemaSql}};
  return steps;
}

}  // namespace

void EnsureSchema(Database& db) {
  static_assert(kSchemaVersion >= 1);
  if (Migrations().size() != static_cast<size_t>(kSchemaVersion))
    throw std::logic_error("schema migrations and kSchemaVersion disagree");
  const int version = static_cast<int>(db.QueryInt("PRAGMA user_version"));
  if (version > kSchemaVersion)
    throw std::runtime_error(fmt::format("database schema version {} is newer than this studyrun ({}); upgrade studyrun",
                                         version, kSchemaVersion));
  if (version == kSchemaVersion) return;
  Transaction txn(db);  // all steps or none
  for (int v = version; v < kSchemaVersion; ++v) db.Exec(Migrations()[static_cast<size_t>(v)].sql());
  db.Exec(fmt::format("PRAGMA user_version = {}", kSchemaVersion));
  txn.Commit();
}

}  // namespace studyrun::store
