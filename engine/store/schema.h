#pragma once
#include <cstdint>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "engine/store/sqlite.h"

namespace studyrun::store {

/// A step of the database schema: schemas/migrations/NNN-name.sql (step N),
/// embedded at build time. A step is frozen once released: databases exist
/// that it wrote, so a change is a new step (schemas/migrations/README.md).
struct SchemaStep {
  const char* file;  ///< "005-finite-element.sql"
  const char* sql;   ///< its text, run as one script
};
/// Schema version written to PRAGMA user_version: the number of steps.
extern const int kSchemaVersion;
/// The steps in order: SchemaSteps()[i] brings user_version i to i + 1.
const SchemaStep* SchemaSteps();
/// Text of step 1 (schemas/migrations/001-first-release.sql).
const char* ResultsSchemaSql();
/// PRAGMA application_id of a studyrun database ("srun"), set from version 2.
inline constexpr int64_t kApplicationId = 0x7372756e;

/// Refuses (StoreError naming the file) a database that is not studyrun's: a
/// file that is not SQLite, or one holding other tables. An empty database is
/// accepted only when `allow_empty` (a run creates its schema in it).
void CheckStudyrunDatabase(Database& db, bool allow_empty);

/// Creates the schema in an empty database, or migrates an older one step by
/// step to kSchemaVersion (all steps in one transaction), then rebuilds the
/// `cases` view; refuses a database written by a newer studyrun. Throws
/// std::logic_error when a model parameter has no `study_cases` column after
/// the last step (a parameter added without its step file).
void EnsureSchema(Database& db);
/// The model parameters' `study_cases` columns that `db` lacks (none once
/// EnsureSchema has run, unless a step file is missing).
std::vector<std::string> MissingParameterColumns(Database& db);

/// A swept field of a list of records, as a column of the `cases` view.
struct RecordAxisColumn {
  std::string column_name;  ///< rotor_disks_0_mass
  std::string path;         ///< model.rotor.disks[0].mass
  std::string list_column;  ///< rotor_disks
  std::string json_path;    ///< $[0].mass
};
/// The column of a sweep path below `model` ("rotor.disks[0].mass"), or
/// nullopt when the path is not a field of a record.
std::optional<RecordAxisColumn> RecordAxisOf(const std::string& path);
/// The `cases` view: every parameter column, then one per record axis and
/// one per swept analysis setting.
std::string CasesViewSql(const std::vector<RecordAxisColumn>& record_axes, const std::vector<std::string>& setting_columns);
/// Records the swept analysis settings among `paths` ("transient.initial.eccentricity")
/// and rebuilds the `cases` view when one is new.
void AddSettingAxes(Database& db, const std::vector<std::string>& paths);
/// Records the record axes among `paths` (sweep paths below `model`) and
/// rebuilds the `cases` view when one is new.
void AddRecordAxes(Database& db, const std::vector<std::string>& paths);
/// The analytic regime of a case_results row `o`, as SQL: backward_whip
/// (whip predicted), backward_whirl (bands, no whip) or none.
inline constexpr const char* kAnalyticRegimeSql =
    "CASE WHEN o.whip_hz IS NOT NULL THEN 'backward_whip' WHEN o.band_count > 0 THEN 'backward_whirl' ELSE 'none' END";

/// sweep.refine along a model axis: the regime_boundaries view gains the
/// boundaries along that axis's column (`axis` its key, model.<path>), by the
/// transient regime at each speed, or (`analytic`) by the analytic regime.
void AddAxisBoundaries(Database& db, const std::string& axis, const std::string& column, double tolerance, bool exhausted,
                       bool analytic = false);
/// Records that the plan of the study text `study_hash` holds the case ids
/// of `ranges` (inclusive), making them current once a run of that text is
/// its study's latest. The ranges add to those the text has (a shard
/// run of a plan never shrinks it).
void AddPlanRanges(Database& db, const std::string& study_hash, const std::vector<std::pair<int64_t, int64_t>>& ranges);
/// Consecutive ids as inclusive ranges: {1, 2, 3, 7} -> {1..3, 7..7}.
std::vector<std::pair<int64_t, int64_t>> CompressIds(const std::vector<int64_t>& ids);

/// Recreates the `cases` view from the registry and `record_axes`.
void RebuildCasesView(Database& db);

/// Writes the `parameters` and `regimes` tables from the engine's registries
/// (the model-parameter registry and the transient regimes).
void WriteRegistries(Database& db);

}  // namespace studyrun::store
