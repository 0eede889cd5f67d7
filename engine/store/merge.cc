#include "engine/store/merge.h"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

#include "engine/store/result_store.h"
#include "engine/store/schema.h"
#include "engine/store/sqlite.h"

namespace studyrun::store {

namespace {

// What makes two databases shards of one plan: the study, its text and the model version.
struct Identity {
  std::string study, study_hash, model_version;
  bool operator==(const Identity& o) const {
    return study == o.study && study_hash == o.study_hash && model_version == o.model_version;
  }
};

Identity ReadIdentity(const std::string& path) {
  try {
    Database db(path, Database::Mode::kReadOnly);
    CheckStudyrunDatabase(db, /*allow_empty=*/false);
    const int64_t version = db.QueryInt("PRAGMA user_version");
    if (version != kSchemaVersion)
      throw MergeRefused(fmt::format("{}: schema version {}, this studyrun writes {}: run it with this studyrun first", path,
                                     version, kSchemaVersion));
    Statement s(db, "SELECT DISTINCT study, study_hash, model_version FROM runs");
    std::vector<Identity> found;
    while (s.Step()) found.push_back({s.Text(0), s.Text(1), s.Text(2)});
    if (found.size() != 1)
      throw MergeRefused(fmt::format("{}: holds {} study texts; a shard holds the runs of one study text", path,
                                     found.size()));
    return found.front();
  } catch (const StoreError& e) {
    throw MergeRefused(e.what());
  }
}

bool Exists(const std::string& path) { return access(path.c_str(), F_OK) == 0; }

// ATTACH a source as `src`, by a plain file name (never a URI).
void AttachAsSrc(Database& db, const std::string& path) {
  Statement attach(db, "ATTACH ? AS src");
  attach.Bind(1, std::string_view(path.rfind("file:", 0) == 0 ? "./" + path : path));
  attach.Run();
}

// Columns of a table, but the first (the case id, or the run id).
std::vector<std::string> ColumnsAfterFirst(Database& db, const std::string& table) {
  std::vector<std::string> out;
  Statement s(db, "SELECT name FROM pragma_table_info('" + table + "') ORDER BY cid");
  bool first = true;
  while (s.Step()) {
    if (!first) out.push_back(s.Text(0));
    first = false;
  }
  return out;
}

// SELECT list copying `columns` of alias `a`, with a run id (run_id /
// planned_by) mapped to the output's through temp.merge_runs (alias mr).
std::string CopyList(const std::vector<std::string>& columns, const std::string& a) {
  std::string list;
  for (const auto& c : columns) list += ", " + ((c == "run_id" || c == "planned_by") ? std::string("mr.new_id") : a + "." + c);
  return list;
}

// The join that CopyList's mapped run id needs ("" when the table has none).
std::string RunJoin(const std::vector<std::string>& columns, const std::string& a) {
  for (const auto& c : columns)
    if (c == "run_id" || c == "planned_by") return fmt::format(" LEFT JOIN temp.merge_runs mr ON mr.old_id = {}.{}", a, c);
  return "";
}

std::string Joined(const std::vector<std::string>& columns) {
  std::string out;
  for (const auto& c : columns) out += ", " + c;
  return out;
}

}  // namespace

MergeSummary Merge(const std::string& output, const std::vector<std::string>& shards) {
  // Check every input before writing anything.
  std::vector<std::string> sources;
  if (Exists(output)) sources.push_back(output);
  for (const auto& s : shards) sources.push_back(s);
  if (shards.empty()) throw MergeRefused("merge needs at least one shard database");
  for (const auto& s : sources)
    if (!Exists(s)) throw MergeRefused(fmt::format("{}: no such database", s));
  const Identity identity = ReadIdentity(sources.front());
  for (size_t k = 1; k < sources.size(); ++k) {
    const std::string& s = sources[k];
    const Identity other = ReadIdentity(s);
    if (!(other == identity))
      throw MergeRefused(fmt::format("{}: holds study '{}' of another study text or model version than {} ({}, {})", s,
                                     other.study, sources.front(), other.study_hash.substr(0, 12), other.model_version));
  }

  // OUT must not change under a run writing it while it is replaced.
  struct Lock {
    int fd;
    ~Lock() {
      if (fd >= 0) close(fd);
    }
  } out_lock{Exists(output) ? LockDatabaseFile(output) : -1};
  const std::string temp = output + ".merging";
  for (const char* suffix : {"", "-wal", "-shm"}) std::remove((temp + suffix).c_str());
  MergeSummary summary;
  summary.inputs = shards.size();
  {
    ResultStore store(temp);  // the schema and registries, locked for this merge
    Database& db = store.db();
    // SQLite attaches outside transactions: one transaction per source. The
    // whole merge is still all or nothing for OUT, by the final rename; so the
    // temporary file needs no journal, and its hash index is built once at the
    // end (a sort) instead of row by row.
    db.Exec("PRAGMA journal_mode = OFF");
    db.Exec("PRAGMA synchronous = OFF");
    db.Exec("DROP INDEX study_cases_by_hash");
    db.Exec("PRAGMA temp.cache_size = -65536");
    db.Exec("CREATE TEMP TABLE merge_cases (plan_index INTEGER, source INTEGER, old_id INTEGER, rank INTEGER)");
    // Pass 1: every stored copy of every case, appended (the choice is one sort below).
    for (size_t source = 0; source < sources.size(); ++source) {
      AttachAsSrc(db, sources[source]);
      Transaction txn(db);
      db.Exec(fmt::format(
          "INSERT INTO temp.merge_cases SELECT c.plan_index, {}, c.case_id,"
          " CASE o.status WHEN 'done' THEN 0 WHEN 'failed' THEN 1 ELSE 2 END"
          " FROM src.study_cases c LEFT JOIN src.case_results o ON o.case_id = c.case_id",
          source));
      txn.Commit();
      db.Exec("DETACH src");
    }
    // One copy of each case is kept: done before failed before pending, the
    // first source on a tie. One study text is one plan, so the plan index
    // stands for the content hash. Case ids follow plan order, as one machine
    // numbers them; the map is keyed by (source, old id), filled in key order.
    db.Exec("CREATE TEMP TABLE merge_ids (source INTEGER, old_id INTEGER, new_id INTEGER, PRIMARY KEY (source, old_id))"
            " WITHOUT ROWID");
    db.Exec("INSERT INTO temp.merge_ids SELECT source, old_id, row_number() OVER (ORDER BY plan_index) FROM"
            " (SELECT plan_index, source, old_id, row_number() OVER (PARTITION BY plan_index ORDER BY rank, source) AS copy"
            "  FROM temp.merge_cases) WHERE copy = 1 ORDER BY source, old_id");
    db.Exec("DROP TABLE temp.merge_cases");
    summary.cases = static_cast<size_t>(db.QueryInt("SELECT count(*) FROM temp.merge_ids"));
    if (Exists(output))
      summary.added = summary.cases - static_cast<size_t>(db.QueryInt("SELECT count(*) FROM temp.merge_ids WHERE source = 0"));
    else
      summary.added = summary.cases;

    const auto run_columns = ColumnsAfterFirst(db, "runs");
    const auto case_columns = ColumnsAfterFirst(db, "study_cases");
    const std::vector<std::string> result_tables = {"case_results",    "whirl_bands",    "friction_curve_points",
                                                    "synchronous_points", "transient_runs", "series_points",
                                                    "track_points",    "rotor_mode_sets", "whirl_mode_rows", "case_settings"};
    // Pass 2: every source's runs (once each, however often it is merged) and its kept cases.
    for (size_t source = 0; source < sources.size(); ++source) {
      AttachAsSrc(db, sources[source]);
      Transaction txn(db);
      const std::string same_run =
          "m.started_at = r.started_at AND m.host IS r.host AND m.study_hash = r.study_hash AND m.jobs IS r.jobs"
          " AND m.shard_index IS r.shard_index AND m.shard_count IS r.shard_count";
      db.Exec(fmt::format("INSERT INTO main.runs ({0}) SELECT {1} FROM src.runs r"
                          " WHERE NOT EXISTS (SELECT 1 FROM main.runs m WHERE {2}) ORDER BY r.run_id",
                          Joined(run_columns).substr(2), CopyList(run_columns, "r").substr(2), same_run));
      db.Exec("DROP TABLE IF EXISTS temp.merge_runs");
      db.Exec("CREATE TEMP TABLE merge_runs (old_id INTEGER PRIMARY KEY, new_id INTEGER)");
      db.Exec(fmt::format("INSERT INTO temp.merge_runs SELECT r.run_id, (SELECT m.run_id FROM main.runs m WHERE {})"
                          " FROM src.runs r",
                          same_run));
      db.Exec(fmt::format("INSERT INTO main.study_cases (case_id{0}) SELECT i.new_id{1} FROM src.study_cases c"
                          " JOIN temp.merge_ids i ON i.source = {2} AND i.old_id = c.case_id{3}",
                          Joined(case_columns), CopyList(case_columns, "c"), source, RunJoin(case_columns, "c")));
      for (const auto& table : result_tables) {
        // An empty table costs a probe per kept case otherwise (the join runs from the id map).
        if (db.QueryInt("SELECT EXISTS (SELECT 1 FROM src." + table + ")") == 0) continue;
        const auto columns = ColumnsAfterFirst(db, table);
        db.Exec(fmt::format("INSERT INTO main.{0} (case_id{1}) SELECT i.new_id{2} FROM src.{0} t"
                            " JOIN temp.merge_ids i ON i.source = {3} AND i.old_id = t.case_id{4}",
                            table, Joined(columns), CopyList(columns, "t"), source, RunJoin(columns, "t")));
      }
      db.Exec("INSERT OR IGNORE INTO main.record_axes SELECT * FROM src.record_axes");
      db.Exec("INSERT OR IGNORE INTO main.setting_axes SELECT * FROM src.setting_axes");
      txn.Commit();
      db.Exec("DETACH src");
    }
    RebuildCasesView(db);
    // The merged plan is current: every case of each study, under the shards' study text.
    Statement studies(db, "SELECT DISTINCT study FROM study_cases");
    std::vector<std::string> names;
    while (studies.Step()) names.push_back(studies.Text(0));
    for (const auto& study : names) {
      Statement hash(db, "SELECT study_hash FROM runs WHERE study = ? ORDER BY run_id DESC LIMIT 1");
      hash.Bind(1, std::string_view(study));
      if (!hash.Step()) continue;
      const std::string study_hash = hash.Text(0);
      Statement ids(db, "SELECT case_id FROM study_cases WHERE study = ? ORDER BY case_id");
      ids.Bind(1, std::string_view(study));
      std::vector<int64_t> all;
      while (ids.Step()) all.push_back(ids.Int(0));
      Transaction txn(db);
      AddPlanRanges(db, study_hash, CompressIds(all));
      txn.Commit();
    }
    db.Exec("CREATE UNIQUE INDEX study_cases_by_hash ON study_cases (study, hash)");
    db.Exec("PRAGMA journal_mode = WAL");  // as every study database
  }  // closed
  if (std::rename(temp.c_str(), output.c_str()) != 0) throw StoreError(fmt::format("{}: cannot replace it with the merged database {}", output, temp));
  return summary;
}

}  // namespace studyrun::store
