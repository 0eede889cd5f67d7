#include "engine/store/schema.h"

#include <stdexcept>

#include <fmt/format.h>

namespace studyrun::store {

void EnsureSchema(Database& db) {
  const int version = static_cast<int>(db.QueryInt("PRAGMA user_version"));
  if (version > kSchemaVersion)
    throw std::runtime_error(fmt::format("database schema version {} is newer than this studyrun ({}); upgrade studyrun",
                                         version, kSchemaVersion));
  if (version == kSchemaVersion) return;
  Transaction txn(db);
  if (version == 0) {
    db.Exec(ResultsSchemaSql());
  }
  // Future migrations go here: if (version < 2) { ALTER TABLE ...; } and so on.
  db.Exec(fmt::format("PRAGMA user_version = {}", kSchemaVersion));
  txn.Commit();
}

}  // namespace studyrun::store
