#include "engine/store/schema.h"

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
    columns += fmt::format(", (SELECT s.value FROM case_settings s WHERE s.case_id = c.case_id AND s.column_name = '{0}') AS {0}",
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
  static const std::regex form(R"(([a-z_.]+)\[([0-9]+)\]\.([a-z_]+))");
  std::smatch m;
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

// Version 3: the registries the data is read with. `parameters` gives every
// model column its path, unit, rule and meaning; `regimes` the transient
// regimes. Refreshed from the engine's registries by every run.
const char* RegistryTablesSql() {
  return R"SQL(
CREATE TABLE IF NOT EXISTS parameters (
  path        TEXT PRIMARY KEY,   -- key in a study file, e.g. model.rotor.mass
  column_name TEXT NOT NULL,      -- its column in `cases`
  kind        TEXT NOT NULL,      -- real, integer, word, real_or_list
  unit        TEXT NOT NULL,      -- SI unit, '' for dimensionless
  rule        TEXT NOT NULL,      -- '> 0', '>= 0' or ''
  default_value TEXT,             -- NULL: required (or derived)
  applies_to  TEXT NOT NULL,      -- all, jeffcott, uniform_beam
  meaning     TEXT NOT NULL
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS regimes (
  name    TEXT PRIMARY KEY,       -- as in transient.regime
  i       INTEGER NOT NULL,       -- display order
  meaning TEXT NOT NULL
) WITHOUT ROWID;
)SQL";
}

// Version 4: a run records which shard of its plan it ran (NULL: the whole
// plan), so that merge can tell the shards of one plan apart.
const char* ShardColumnsSql() {
  return R"SQL(
ALTER TABLE runs ADD COLUMN shard_index INTEGER;  -- K of --shard K/N (1-based)
ALTER TABLE runs ADD COLUMN shard_count INTEGER;  -- N
)SQL";
}

// ALTER TABLE statements that give `study_cases` the columns of the model
// parameters [first, last) of the registry.
std::string AddParameterColumnsSql(size_t first, size_t last) {
  std::string out;
  const auto& specs = model::ModelParameters();
  for (size_t p = first; p < last; ++p) {
    const auto kind = specs[p].kind;
    const char* type = kind == model::ParameterKind::kWord || kind == model::ParameterKind::kRecords ? "TEXT"
                       : kind == model::ParameterKind::kBoolean || kind == model::ParameterKind::kInteger ? "INTEGER"
                                                                                                         : "REAL";
    out += fmt::format("ALTER TABLE study_cases ADD COLUMN {} {};\n", model::ColumnName(specs[p]), type);
  }
  return out;
}

// Version 5: finite-element rotors and the modal analysis. The model
// parameters added after the first release get their `study_cases` columns;
// the modes each case used (`rotor_modes`) and the whirl modes of the modal
// analysis (`modes`) get their tables; `record_axes` lists the swept fields of
// lists of records (model.rotor.disks[0].mass), which the `cases` view shows
// as columns of their own (rotor_disks_0_mass).
const char* FiniteElementSql() {
  static const std::string sql = [] {
    std::string out;
    out += AddParameterColumnsSql(model::kFirstReleaseParameters, model::kFiniteElementParameters);
    out += R"SQL(
CREATE TABLE IF NOT EXISTS record_axes (
  column_name TEXT PRIMARY KEY,   -- its column in `cases`, e.g. rotor_disks_0_mass
  path        TEXT NOT NULL,      -- the sweep axis, e.g. model.rotor.disks[0].mass
  list_column TEXT NOT NULL,      -- the JSON list it reads, e.g. rotor_disks
  json_path   TEXT NOT NULL       -- e.g. $[0].mass
) WITHOUT ROWID;
-- Swept analysis settings (analyses.transient.initial.*): each case's value,
-- shown as a column of `cases` (transient_initial_eccentricity).
CREATE TABLE IF NOT EXISTS setting_axes (
  column_name TEXT PRIMARY KEY,   -- e.g. transient_initial_eccentricity
  path        TEXT NOT NULL       -- e.g. analyses.transient.initial.eccentricity
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS case_settings (
  case_id     INTEGER NOT NULL REFERENCES study_cases(case_id),
  column_name TEXT NOT NULL,
  value       REAL NOT NULL,
  PRIMARY KEY (case_id, column_name)
) WITHOUT ROWID;
-- The modes the analytic and transient analyses of a case used, one row per
-- case (a JSON list of [frequency_hz, damping_ratio, shape_at_contact] per
-- mode, lowest first): the `rotor_modes` view unfolds it. One row, not one
-- per mode, keeps the cost per case of a large analytic study low.
CREATE TABLE IF NOT EXISTS rotor_mode_sets (
  case_id INTEGER PRIMARY KEY REFERENCES study_cases(case_id),
  modes   TEXT NOT NULL
);
-- The modal analysis (analyses.modal): whirl modes of the full model per speed.
CREATE TABLE IF NOT EXISTS whirl_mode_rows (
  case_id       INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm     REAL NOT NULL,
  whirl         TEXT NOT NULL CHECK (whirl IN ('forward', 'backward')),
  k             INTEGER NOT NULL,      -- 1 = the lowest of that direction at that speed
  frequency_hz  REAL NOT NULL,
  damping_ratio REAL NOT NULL,
  PRIMARY KEY (case_id, speed_rpm, whirl, k)
) WITHOUT ROWID;
-- frequency_hz: undamped, at rest; damping_ratio: D_kk / (2 omega_k), the
-- modal ratio plus the bearings' diagonal share; shape_at_contact:
-- mass-normalised Phi_k(b) [1/sqrt(kg)].
CREATE VIEW IF NOT EXISTS all_rotor_modes AS
  SELECT s.case_id, m.key + 1 AS k, m.value ->> 0 AS frequency_hz, m.value ->> 1 AS damping_ratio,
         m.value ->> 2 AS shape_at_contact
  FROM rotor_mode_sets s, json_each(s.modes) m;
CREATE VIEW IF NOT EXISTS all_modes AS
  SELECT case_id, speed_rpm, k, frequency_hz, damping_ratio, whirl FROM whirl_mode_rows;
)SQL";
    out += R"SQL(
-- The current plan of each study: the cases the latest run of that study
-- planned, as ranges of case ids per study text (shards of one plan share
-- their text, so they share their ranges). Views show the current plan; the
-- all_* views keep the history. A study with no ranges (a database written
-- before this step) has all of its cases current.
CREATE TABLE IF NOT EXISTS plan_ranges (
  study_hash TEXT NOT NULL,      -- runs.study_hash of the plans' study text
  lo         INTEGER NOT NULL,   -- case ids lo..hi were planned by it
  hi         INTEGER NOT NULL,
  PRIMARY KEY (study_hash, lo)
) WITHOUT ROWID;
-- ranged = 0: no run of the study recorded its plan (all of its cases are current).
CREATE VIEW IF NOT EXISTS current_plans AS
  SELECT r.study, r.study_hash,
         EXISTS (SELECT 1 FROM plan_ranges q JOIN runs l ON l.study_hash = q.study_hash WHERE l.study = r.study) AS ranged
  FROM runs r WHERE r.run_id = (SELECT max(l.run_id) FROM runs l WHERE l.study = r.study);
CREATE VIEW IF NOT EXISTS current_cases AS
  SELECT c.case_id FROM study_cases c JOIN current_plans p ON p.study = c.study
  WHERE NOT p.ranged
     OR EXISTS (SELECT 1 FROM (SELECT q.hi FROM plan_ranges q WHERE q.study_hash = p.study_hash AND q.lo <= c.case_id
                               ORDER BY q.lo DESC LIMIT 1) WHERE hi >= c.case_id);
-- analytic: whip_search says where whip was looked for: found (whip_hz),
-- beyond_sweep (no +inf -> -inf jump of mu* inside the sweep, or its last
-- band clipped at max_frequency_hz: look higher), none (the jump is inside
-- and no band reaches it: mu below the threshold).
DROP VIEW IF EXISTS analytic;
CREATE VIEW all_analytic AS
  SELECT o.case_id, o.max_frequency_hz, o.band_count, o.whip_hz, o.onset_rpm, o.sign_change_hz,
         o.friction_threshold, o.friction_threshold_hz,
         CASE
           WHEN o.whip_hz IS NOT NULL THEN 'found'
           WHEN o.sign_change_hz IS NULL
                OR EXISTS (SELECT 1 FROM whirl_bands b WHERE b.case_id = o.case_id AND b.clipped = 1) THEN 'beyond_sweep'
           ELSE 'none'
         END AS whip_search
  FROM case_results o WHERE o.band_count IS NOT NULL;
-- whirl_whip_map: every column of `transient` (version 4 lacked steps,
-- rejected_steps, wall_s, spectrum_forward_hz, end_speed_rpm), and a NULL
-- predicted_regime where the case has no analytic prediction.
DROP VIEW IF EXISTS whirl_whip_map;
CREATE VIEW all_whirl_whip_map AS
  SELECT c.*,
         t.speed_rpm, t.status AS run_status, t.error AS run_error, t.precession_hz, t.regime,
         t.slip_ratio, t.contact_fraction, t.mean_eccentricity, t.peak_normal_force_n,
         t.mean_normal_force_n, t.spectrum_backward_hz, t.dominant_hz,
         a.whip_hz, a.onset_rpm, b.low_rpm AS whirl_low_rpm, b.high_rpm AS whirl_high_rpm,
         CASE
           WHEN a.band_count IS NULL THEN NULL
           WHEN a.whip_hz IS NOT NULL AND t.speed_rpm > a.onset_rpm THEN 'backward_whip'
           WHEN b.low_rpm IS NOT NULL AND t.speed_rpm >= b.low_rpm AND t.speed_rpm <= b.high_rpm THEN 'backward_whirl'
           ELSE 'none'
         END AS predicted_regime,
         t.spectrum_forward_hz, t.end_speed_rpm, t.steps, t.rejected_steps, t.wall_s
  FROM transient_runs t
  JOIN all_cases c ON c.case_id = t.case_id
  LEFT JOIN case_results a ON a.case_id = t.case_id
  LEFT JOIN whirl_bands b ON b.case_id = t.case_id AND b.k = 1;
)SQL";
    return out + CasesViewSql({}, {});
  }();
  return sql.c_str();
}

// Step i brings a database from user_version i to i + 1. Version 0 is an empty
// file: the first step creates schemas/results.sql. A change to the schema
// appends a step (ALTER TABLE / CREATE ... / data moves), bumps kSchemaVersion
// and updates results.sql for new databases only where a step cannot serve.
// Step 5's second half: each case view V of the earlier steps becomes
// all_V (its definition, renamed), and V the same rows of the current plan.
void CurrentPlanViews(Database& db) {
  for (const char* view : {"whirl_ranges", "whip", "friction_curve", "synchronous_rub", "transient", "series",
                           "precession_track"}) {
    Statement s(db, "SELECT sql FROM sqlite_master WHERE type = 'view' AND name = ?");
    s.Bind(1, std::string_view(view));
    if (!s.Step()) throw StoreError(fmt::format("{}: the view {} is missing", db.path(), view));
    std::string sql = s.Text(0);
    const size_t as = sql.find(" AS");
    sql = fmt::format("CREATE VIEW all_{}{}", view, sql.substr(as));
    db.Exec(fmt::format("DROP VIEW {}", view));
    db.Exec(sql);
  }
  for (const char* view : {"whirl_ranges", "whip", "analytic", "friction_curve", "synchronous_rub", "transient", "series",
                           "precession_track", "whirl_whip_map", "rotor_modes", "modes"})
    db.Exec(fmt::format("DROP VIEW IF EXISTS {0}; CREATE VIEW {0} AS SELECT v.* FROM all_{0} v "
                        "WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id)",
                        view));
}

// Version 6: the stator types (point_mass, rotor_only, nested, modal) and
// their lists get their `study_cases` columns, and `cases` shows them; the
// `sensitivity` table holds what studyrun sensitivity computes, and
// `refinements` with the `regime_boundaries` view what sweep.refine found. A case
// stored before with a stator mass was a point-mass stator and keeps its
// hash; one with mass 0 (Yu et al.'s model in its transient then) keeps a
// NULL stator_type, and no new case shares its hash.
const char* StatorTypesAndStudyToolsSql() {
  static const std::string sql =
      AddParameterColumnsSql(model::kFiniteElementParameters, model::ModelParameters().size()) +
      "UPDATE study_cases SET stator_type = 'point_mass' WHERE stator_mass > 0;\n" + std::string(R"SQL(
-- studyrun sensitivity: Sobol indices of an output over a Saltelli design's axes.
CREATE TABLE IF NOT EXISTS sensitivity (
  output      TEXT NOT NULL,     -- view.column, e.g. whip.onset_rpm
  parameter   TEXT NOT NULL,     -- the sample axis, e.g. model.contact.friction
  first_order REAL NOT NULL,     -- S_i (Saltelli 2010)
  first_low   REAL, first_high REAL,   -- 95 % bootstrap interval
  total       REAL NOT NULL,     -- ST_i (Jansen)
  total_low   REAL, total_high REAL,
  rows        INTEGER NOT NULL,  -- base rows used (those with the output everywhere)
  speed_rpm   REAL,              -- the speed of a transient output, else NULL
  PRIMARY KEY (output, parameter)
) WITHOUT ROWID;
-- sweep.refine: how each case's refinement ended.
CREATE TABLE IF NOT EXISTS refinements (
  case_id          INTEGER PRIMARY KEY REFERENCES study_cases(case_id),
  axis             TEXT NOT NULL,     -- analyses.transient.speeds_rpm
  tolerance        REAL NOT NULL,     -- axis units
  runs             INTEGER NOT NULL,  -- runs the refinement added to the case
  budget_exhausted INTEGER NOT NULL   -- 1: max_runs ended it with a boundary still wider than the tolerance
);
-- Where the regime changes between neighbouring speeds of a case, with the
-- analytic model's value for that boundary: the first band's lower edge
-- (no contact -> rolling whirl) or the whip onset (whirl -> whip).
CREATE VIEW IF NOT EXISTS all_regime_boundaries AS
  SELECT b.case_id, 'analyses.transient.speeds_rpm' AS axis, b.below_value, b.above_value, b.regime_below, b.regime_above,
         CASE
           WHEN 'backward_whip' IN (b.regime_below, b.regime_above) THEN a.onset_rpm
           WHEN 'backward_whirl' IN (b.regime_below, b.regime_above) THEN w.low_rpm
         END AS analytic_value,
         b.above_value - b.below_value AS width,
         CASE WHEN r.tolerance IS NULL THEN NULL ELSE (b.above_value - b.below_value <= r.tolerance) END AS within_tolerance,
         r.budget_exhausted
  FROM (SELECT case_id, lag(speed_rpm) OVER win AS below_value, speed_rpm AS above_value,
               lag(regime) OVER win AS regime_below, regime AS regime_above
        FROM transient_runs WINDOW win AS (PARTITION BY case_id ORDER BY speed_rpm)) b
  LEFT JOIN case_results a ON a.case_id = b.case_id
  LEFT JOIN whirl_bands w ON w.case_id = b.case_id AND w.k = 1
  LEFT JOIN refinements r ON r.case_id = b.case_id
  WHERE b.regime_below IS NOT NULL AND b.regime_below <> b.regime_above;
CREATE VIEW IF NOT EXISTS regime_boundaries AS
  SELECT v.* FROM all_regime_boundaries v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
)SQL");
  return sql.c_str();
}

struct Migration {
  const char* (*sql)();
  void (*after)(Database&) = nullptr;  ///< work the SQL text cannot express
};
const std::vector<Migration>& Migrations() {
  static const std::vector<Migration> steps = {{ResultsSchemaSql},
                                               {UniqueCaseHashSql},
                                               {RegistryTablesSql},
                                               {ShardColumnsSql},
                                               {FiniteElementSql, CurrentPlanViews},
                                               {StatorTypesAndStudyToolsSql, RebuildCasesView}};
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
  for (int v = version; v < kSchemaVersion; ++v) {
    const Migration& step = Migrations()[static_cast<size_t>(v)];
    db.Exec(step.sql());
    if (step.after) step.after(db);
  }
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
    const char* rule = model::ToString(spec.rule);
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
