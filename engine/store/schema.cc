#include "engine/store/schema.h"

#include <unistd.h>

#include <algorithm>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "engine/model/parameters.h"
#include "engine/transient/run_result.h"

namespace studyrun::store {

std::string CasesViewSql(const std::vector<RecordAxisColumn>& record_axes, const std::vector<std::string>& setting_columns) {
  std::string columns, aliases;
  for (const auto& spec : model::ModelParameters()) {
    columns += ", c." + model::ColumnName(spec);
    // The same column under a name that says its unit (contact_clearance_m).
    if (const std::string unit = model::UnitSuffix(spec.unit); !unit.empty() && spec.kind != model::ParameterKind::kRecords)
      aliases += fmt::format(", c.{0} AS {0}{1}", model::ColumnName(spec), unit);
  }
  for (const auto& axis : record_axes)
    columns += fmt::format(", json_extract(c.{}, '{}') AS {}", axis.list_column, axis.json_path, axis.column_name);
  for (const auto& column : setting_columns)
    // The start (analyses.transient.initial.from) is stored as 1 = analytic,
    // 0 = default, and shown as its word.
    columns += column == "transient_initial_from"
                   ? fmt::format(", (SELECT CASE s.value WHEN 1 THEN 'analytic' ELSE 'default' END FROM case_settings s"
                                 " WHERE s.case_id = c.case_id AND s.column_name = '{0}') AS {0}",
                                 column)
                   : fmt::format(", (SELECT s.value FROM case_settings s WHERE s.case_id = c.case_id AND"
                                 " s.column_name = '{0}') AS {0}",
                                 column);
  columns += aliases;
  return fmt::format(
      "DROP VIEW IF EXISTS all_cases;\n"
      "CREATE VIEW all_cases AS\n"
      "  SELECT c.case_id, c.study, coalesce(o.status, 'pending') AS status, o.error{},\n"
      "         c.hash, c.plan_index, o.run_id, o.elapsed_s\n"
      "  FROM study_cases c LEFT JOIN case_results o ON o.case_id = c.case_id;\n"
      "DROP VIEW IF EXISTS cases;\n"
      "CREATE VIEW cases AS SELECT v.* FROM all_cases v\n"
      "  WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);\n",
      columns);
}

std::optional<RecordAxisColumn> RecordAxisOf(const std::string& path) {
  // A later contact's field (contacts[1].clearance, contacts[2].stator.mass):
  // record k - 1 of more_contacts, its stator's fields flat (model.h, ContactRecord).
  static const std::regex contact(R"(contacts\[([0-9]+)\]\.([a-z_]+)(\.([a-z_]+))?)");
  std::smatch m;
  if (std::regex_match(path, m, contact) && std::stoi(m[1].str()) > 0) {
    const std::string field = model::ContactRecordField(m[4].matched ? m[2].str() + "." + m[4].str() : m[2].str());
    return RecordAxisColumn{model::ColumnName(path), "model." + path, std::string(model::kMoreContacts),
                            fmt::format("$[{}].{}", std::stoi(m[1].str()) - 1, field)};
  }
  static const std::regex form(R"(([a-z_.]+)\[([0-9]+)\]\.([a-z_]+))");
  if (!std::regex_match(path, m, form)) return std::nullopt;
  return RecordAxisColumn{model::ColumnName(path), "model." + path, model::ColumnName(m[1].str()),
                          fmt::format("$[{}].{}", m[2].str(), m[3].str())};
}

void AddAxisBoundaries(Database& db, const std::string& axis, const std::string& column, double tolerance, bool exhausted,
                       bool analytic) {
  // Neighbours along the axis column with every other model column (and the
  // speed) equal, among the current cases of each study.
  std::string others;
  for (const auto& spec : model::ModelParameters())
    if (model::ColumnName(spec) != column) others += ", c." + model::ColumnName(spec);
  const std::string source =
      analytic ? fmt::format("SELECT o.case_id, NULL AS speed_rpm, {} AS regime FROM case_results o WHERE o.band_count IS NOT NULL",
                             kAnalyticRegimeSql)
               : std::string("SELECT case_id, speed_rpm, regime FROM transient_runs");
  db.Exec("DROP VIEW IF EXISTS regime_boundaries; DROP VIEW IF EXISTS all_regime_boundaries_along_model");
  db.Exec(fmt::format(
      "CREATE VIEW all_regime_boundaries_along_model AS "
      "SELECT b.case_id, '{0}' AS axis, b.below_value, b.above_value, b.regime_below, b.regime_above, "
      "NULL AS analytic_value, b.above_value - b.below_value AS width, "
      "(b.above_value - b.below_value <= {2:.17g}) AS within_tolerance, {3} AS budget_exhausted, b.speed_rpm "
      "FROM (SELECT t.case_id, t.speed_rpm, lag(c.{1}) OVER win AS below_value, c.{1} AS above_value, "
      "lag(t.regime) OVER win AS regime_below, t.regime AS regime_above "
      "FROM ({5}) t JOIN study_cases c ON c.case_id = t.case_id "
      "WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = t.case_id) "
      "WINDOW win AS (PARTITION BY c.study{4}, t.speed_rpm ORDER BY c.{1})) b "
      "WHERE b.regime_below IS NOT NULL AND b.regime_below <> b.regime_above",
      axis, column, tolerance, exhausted ? 1 : 0, others, source));
  // The speed axis's boundaries, then the model axis's (with the speed they hold at).
  db.Exec("CREATE VIEW regime_boundaries AS "
          "SELECT v.*, NULL AS speed_rpm FROM all_regime_boundaries v "
          "WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id) "
          "UNION ALL SELECT * FROM all_regime_boundaries_along_model");
}

void AddPlanRanges(Database& db, const std::string& study_hash, const std::vector<std::pair<int64_t, int64_t>>& ranges) {
  // The ranges of one study text stay disjoint (current_cases takes a case's
  // range to be the one with the largest lo <= its id), and a plan registered
  // again only ever adds to them: a shard of the plan (1, 4, 7, ...) run into
  // a database that holds the whole plan (1..18) must not replace 1..18 by
  // 1..1. Each new range absorbs the stored ranges it overlaps or touches.
  const std::string_view hash(study_hash);
  Statement before(db, "SELECT lo, hi FROM plan_ranges WHERE study_hash = ? AND lo <= ? ORDER BY lo DESC LIMIT 1");
  Statement reach(db, "SELECT max(hi) FROM plan_ranges WHERE study_hash = ? AND lo BETWEEN ? AND ?");
  Statement erase(db, "DELETE FROM plan_ranges WHERE study_hash = ? AND lo BETWEEN ? AND ?");
  Statement insert(db, "INSERT INTO plan_ranges (study_hash, lo, hi) VALUES (?,?,?)");
  for (auto [lo, hi] : ranges) {
    before.Bind(1, hash).Bind(2, lo);
    const bool touches = before.Step() && before.Int(1) >= lo - 1;
    const bool covered = touches && before.Int(1) >= hi;  // a resume: nothing to write
    if (touches) {
      hi = std::max(hi, before.Int(1));
      lo = before.Int(0);
    }
    before.Reset();
    if (covered) continue;
    for (;;) {  // ranges that start inside or right after this one extend it
      reach.Bind(1, hash).Bind(2, lo).Bind(3, hi + 1);
      const bool longer = reach.Step() && reach.ColumnKind(0) != Statement::Kind::kNull && reach.Int(0) > hi;
      const int64_t reached = longer ? reach.Int(0) : hi;
      reach.Reset();
      if (!longer) break;
      hi = reached;
    }
    erase.Bind(1, hash).Bind(2, lo).Bind(3, hi + 1).Run();
    insert.Bind(1, hash).Bind(2, lo).Bind(3, hi).Run();
  }
}

std::vector<std::pair<int64_t, int64_t>> CompressIds(const std::vector<int64_t>& ids) {
  std::vector<std::pair<int64_t, int64_t>> ranges;
  for (int64_t id : ids) {
    if (!ranges.empty() && ranges.back().second + 1 == id)
      ranges.back().second = id;
    else
      ranges.emplace_back(id, id);
  }
  return ranges;
}

void AddSettingAxes(Database& db, const std::vector<std::string>& paths) {
  bool added = false;
  for (const auto& path : paths) {
    Statement insert(db, "INSERT OR IGNORE INTO setting_axes (column_name, path) VALUES (?,?)");
    insert.Bind(1, std::string_view(model::ColumnName(path))).Bind(2, std::string_view("analyses." + path)).Run();
    added = added || db.Changes() > 0;
  }
  if (added) RebuildCasesView(db);
}

void AddRecordAxes(Database& db, const std::vector<std::string>& paths) {
  bool added = false;
  for (const auto& path : paths) {
    const auto axis = RecordAxisOf(path);
    if (!axis) continue;
    Statement insert(db, "INSERT OR IGNORE INTO record_axes (column_name, path, list_column, json_path) VALUES (?,?,?,?)");
    insert.Bind(1, std::string_view(axis->column_name)).Bind(2, std::string_view(axis->path));
    insert.Bind(3, std::string_view(axis->list_column)).Bind(4, std::string_view(axis->json_path)).Run();
    added = added || db.Changes() > 0;
  }
  if (added) RebuildCasesView(db);
}

void RebuildCasesView(Database& db) {
  std::vector<RecordAxisColumn> axes;
  Statement s(db, "SELECT column_name, path, list_column, json_path FROM record_axes ORDER BY column_name");
  while (s.Step()) axes.push_back({s.Text(0), s.Text(1), s.Text(2), s.Text(3)});
  std::vector<std::string> settings;
  Statement t(db, "SELECT column_name FROM setting_axes ORDER BY column_name");
  while (t.Step()) settings.push_back(t.Text(0));
  db.Exec(CasesViewSql(axes, settings));
}

namespace {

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
    // merge locks a new OUT by creating it empty, and builds it beside it.
    if (access((db.path() + ".merging").c_str(), F_OK) == 0)
      throw StoreError(fmt::format("{}: empty: a merge into it is under way or was killed ({}.merging beside it): wait "
                                   "for it to finish, or merge again",
                                   db.path(), db.path()));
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

void RequireCurrentSchema(Database& db) {
  const int64_t version = db.QueryInt("PRAGMA user_version");
  if (version < kSchemaVersion)
    throw StoreError(fmt::format("{}: a database of schema step {}, older than this studyrun's {} (status only reads, it "
                                 "upgrades nothing): studyrun run STUDY.yaml --db {} brings it up to date, its cases kept",
                                 db.path(), version, kSchemaVersion, db.path()));
  if (version > kSchemaVersion)
    throw StoreError(fmt::format("{}: database schema version {} is newer than this studyrun ({}); upgrade studyrun",
                                 db.path(), version, kSchemaVersion));
}

std::vector<std::string> MissingParameterColumns(Database& db) {
  std::vector<std::string> have, missing;
  Statement s(db, "SELECT name FROM pragma_table_info('study_cases')");
  while (s.Step()) have.push_back(s.Text(0));
  for (const auto& spec : model::ModelParameters())
    if (std::find(have.begin(), have.end(), model::ColumnName(spec)) == have.end()) missing.push_back(model::ColumnName(spec));
  return missing;
}

// Step i brings a database from user_version i to i + 1; version 0 is an
// empty file. Each step is a frozen file of schemas/migrations (its own
// column lists, nothing generated from the live registry), so a database
// created now and one migrated from any earlier step end with the same schema.
// Only `cases` follows the live registry: rebuilt after the last step (and
// whenever an axis is added) from the parameters' columns, which a step file
// must have added (checked here, so a missing file fails every test).
void EnsureSchema(Database& db) {
  const int version = static_cast<int>(db.QueryInt("PRAGMA user_version"));
  if (version > kSchemaVersion)
    throw StoreError(fmt::format("{}: database schema version {} is newer than this studyrun ({}); upgrade studyrun",
                                 db.path(), version, kSchemaVersion));
  if (version == kSchemaVersion) return;
  Transaction txn(db);  // all steps or none
  for (int v = version; v < kSchemaVersion; ++v) db.Exec(SchemaSteps()[v].sql);
  if (const auto missing = MissingParameterColumns(db); !missing.empty())
    throw std::logic_error(fmt::format("study_cases has no column {} of the model's parameters: add a schema step file "
                                       "that adds it (schemas/migrations/README.md)",
                                       fmt::join(missing, ", ")));
  RebuildCasesView(db);
  db.Exec(fmt::format("PRAGMA user_version = {}", kSchemaVersion));
  db.Exec(fmt::format("PRAGMA application_id = {}", kApplicationId));
  txn.Commit();
}

void WriteRegistries(Database& db) {
  Transaction txn(db);
  db.Exec("DELETE FROM parameters; DELETE FROM regimes");
  Statement parameter(db,
                      "INSERT INTO parameters (path, column_name, kind, unit, rule, default_value, applies_to, meaning)"
                      " VALUES (?,?,?,?,?,?,?,?)");
  for (const auto& spec : model::ModelParameters()) {
    static const char* kinds[] = {"real", "integer", "word", "real_or_list", "boolean", "records"};
    const std::string rule = model::ToString(spec.rule);
    const std::string applies = model::AppliesText(spec);
    parameter.Bind(1, std::string_view("model." + std::string(spec.path))).Bind(2, std::string_view(model::ColumnName(spec)));
    parameter.Bind(3, std::string_view(kinds[static_cast<int>(spec.kind)])).Bind(4, spec.unit).Bind(5, std::string_view(rule));
    if (model::IsSet(spec.fallback))
      parameter.Bind(6, std::string_view(model::ValueText(spec, spec.fallback)));
    else
      parameter.BindNull(6);
    parameter.Bind(7, std::string_view(applies)).Bind(8, spec.doc).Run();
  }
  Statement regime(db, "INSERT INTO regimes (name, i, meaning) VALUES (?,?,?)");
  int i = 0;
  for (const auto& r : transient::Regimes()) regime.Bind(1, std::string_view(r.name)).Bind(2, i++).Bind(3, std::string_view(r.meaning)).Run();
  txn.Commit();
}

}  // namespace studyrun::store
