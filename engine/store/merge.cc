#include "engine/store/merge.h"

#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <utility>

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
    if (version > kSchemaVersion)  // this studyrun's run refuses it too: only a newer one helps
      throw MergeRefused(fmt::format("{}: schema version {} is newer than this studyrun's ({}): merge it with a newer "
                                     "studyrun",
                                     path, version, kSchemaVersion));
    if (version != kSchemaVersion)
      throw MergeRefused(fmt::format("{}: schema version {}, this studyrun writes {}: run it with this studyrun first", path,
                                     version, kSchemaVersion));
    Statement s(db, "SELECT DISTINCT study, study_hash, model_version FROM runs");
    std::vector<Identity> found;
    while (s.Step()) found.push_back({s.Text(0), s.Text(1), s.Text(2)});
    bool studies = false;
    for (const auto& f : found) studies = studies || f.study != found.front().study;
    if (studies)
      throw MergeRefused(fmt::format("{}: holds several studies (run with --add-study); merge joins the shards of one "
                                     "study: give each study its own shard databases",
                                     path));
    std::vector<std::string> texts;
    for (const auto& f : found)
      if (std::find(texts.begin(), texts.end(), f.study_hash) == texts.end()) texts.push_back(f.study_hash);
    if (found.size() > 1 && texts.size() == 1)
      throw MergeRefused(fmt::format("{}: holds runs of {} model versions (studyrun was upgraded between runs into it); a "
                                     "shard holds the runs of one: run the shard again into a new database",
                                     path, found.size()));
    if (found.size() > 1)
      throw MergeRefused(fmt::format(
          "{}: holds the runs of {} study texts (the study file, if only its description, changed between runs into "
          "it); a shard holds the runs of one: run the shards of the current study file into new databases (move this "
          "one away first; after studyrun submit, remove DIR/shards/*.db and submit again)",
          path, texts.size()));
    if (found.empty()) throw MergeRefused(fmt::format("{}: holds no run: nothing to merge", path));
    return found.front();
  } catch (const StoreError& e) {
    throw MergeRefused(e.what());
  }
}

bool Exists(const std::string& path) { return access(path.c_str(), F_OK) == 0; }

bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  return stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void RemoveWithCompanions(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) std::remove((path + suffix).c_str());
}

// ATTACH a source as `src`, by a plain file name (never a URI).
void AttachAsSrc(Database& db, const std::string& path) {
  Statement attach(db, "ATTACH ? AS src");
  attach.Bind(1, std::string_view(path.rfind("file:", 0) == 0 ? "./" + path : path));
  attach.Run();
}

std::vector<std::string> Columns(Database& db, const std::string& schema, const std::string& table) {
  std::vector<std::string> out;
  Statement s(db, fmt::format("SELECT name FROM pragma_table_info('{}', '{}') ORDER BY cid", table, schema));
  while (s.Step()) out.push_back(s.Text(0));
  return out;
}

bool IsRunId(const std::string& column) { return column == "run_id" || column == "planned_by"; }

// How one table of the schema reaches the output.
struct TableCopy {
  std::string name;
  std::vector<std::string> columns;
  bool by_case = false;  ///< has a case_id: the kept copies' rows, ids mapped through temp.merge_ids
  std::vector<std::string> list_columns;  ///< references to rotor_mode_lists: mapped through temp.merge_lists
};

// The shared lists of rotor modes (schema step 8): each source numbers its
// lists its own way, so they are matched by content (their hash), not copied.
constexpr const char* kModeLists = "rotor_mode_lists";

// Every table of the schema (the fresh output's sqlite_master), but `runs`
// and `plan_ranges` (their own steps) and the registries (tables the new
// store has already filled from the engine's registries): so a table added
// to the schema is carried without a change here.
std::vector<TableCopy> CarriedTables(Database& db) {
  std::vector<std::string> names;
  Statement s(db, "SELECT name FROM main.sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY rowid");
  while (s.Step()) names.push_back(s.Text(0));
  std::vector<TableCopy> out;
  for (const auto& name : names) {
    if (name == "runs" || name == "plan_ranges" || name == kModeLists) continue;
    if (db.QueryInt(fmt::format("SELECT EXISTS (SELECT 1 FROM main.\"{}\")", name)) != 0) continue;  // a registry: rebuilt
    TableCopy t{name, Columns(db, "main", name)};
    for (const auto& c : t.columns) t.by_case = t.by_case || c == "case_id";
    Statement keys(db, fmt::format("SELECT \"from\" FROM pragma_foreign_key_list('{}') WHERE \"table\" = '{}'", name,
                                   kModeLists));
    while (keys.Step()) t.list_columns.push_back(keys.Text(0));
    out.push_back(std::move(t));
  }
  return out;
}

// INSERT ... SELECT of one source's rows of `t`: the case id mapped to the
// kept copy's new id (rows of copies not kept are left), run ids to the
// output's runs (temp.merge_runs).
std::string CopySql(const TableCopy& t, size_t source) {
  std::string into, select, from = fmt::format(" FROM src.\"{}\" t", t.name);
  for (const auto& c : t.columns) {
    into += (into.empty() ? "" : ", ") + c;
    std::string value = "t." + c;
    if (c == "case_id") value = "i.new_id";
    if (std::find(t.list_columns.begin(), t.list_columns.end(), c) != t.list_columns.end()) {
      value = "l_" + c + ".new_id";
      from += fmt::format(" JOIN temp.merge_lists l_{0} ON l_{0}.old_id = t.{0}", c);
    }
    if (IsRunId(c)) {
      value = "r_" + c + ".new_id";
      from += fmt::format(" LEFT JOIN temp.merge_runs r_{0} ON r_{0}.old_id = t.{0}", c);
    }
    select += (select.empty() ? "" : ", ") + value;
  }
  if (t.by_case) from += fmt::format(" JOIN temp.merge_ids i ON i.source = {} AND i.old_id = t.case_id", source);
  return fmt::format("INSERT {}INTO main.\"{}\" ({}) SELECT {}{}", t.by_case ? "" : "OR IGNORE ", t.name, into, select, from);
}

// The source's lists of rotor modes the output lacks, and temp.merge_lists:
// each source list's id in the output. Lists are equal when their hashes are;
// two texts under one hash (never seen: 64 bits of SHA-256) are refused.
void CopyModeLists(Database& db) {
  db.Exec("DROP TABLE IF EXISTS temp.merge_lists");
  db.Exec("CREATE TEMP TABLE merge_lists (old_id INTEGER PRIMARY KEY, new_id INTEGER NOT NULL)");
  Statement clash(db, fmt::format("SELECT s.hash FROM src.{0} s JOIN main.{0} m ON m.hash = s.hash WHERE m.list <> s.list",
                                  kModeLists));
  if (clash.Step())
    throw StoreError(fmt::format("{}: {}: two lists of rotor modes share the hash {}", db.path(), kModeLists, clash.Int(0)));
  db.Exec(fmt::format("INSERT OR IGNORE INTO main.{0} (hash, list) SELECT hash, list FROM src.{0} ORDER BY list_id",
                      kModeLists));
  db.Exec(fmt::format("INSERT INTO temp.merge_lists SELECT s.list_id, m.list_id FROM src.{0} s JOIN main.{0} m"
                      " ON m.hash = s.hash",
                      kModeLists));
}

// Views a run defines beyond the schema (the regime_boundaries of a
// model-axis refinement, the cases view's axis columns) are carried: the
// first source's definition of each view that differs from the new schema's.
void CollectChangedViews(Database& db, std::vector<std::pair<std::string, std::string>>& views) {
  Statement s(db,
              "SELECT v.name, v.sql FROM src.sqlite_master v WHERE v.type = 'view' AND v.sql IS NOT"
              " (SELECT m.sql FROM main.sqlite_master m WHERE m.type = 'view' AND m.name = v.name) ORDER BY v.rowid");
  while (s.Step()) {
    bool known = false;
    for (const auto& [name, sql] : views) known = known || name == s.Text(0);
    if (!known) views.emplace_back(s.Text(0), s.Text(1));
  }
}

// Writes the database of `from` into the file `to` through SQLite, in one
// transaction: a reader of `to` sees its old content or the new one.
void CopyDatabaseInto(Database& from, const std::string& to) {
  Database dest(to, Database::Mode::kReadWriteCreate);
  const int64_t page = dest.QueryInt("PRAGMA page_size");
  if (page != from.QueryInt("PRAGMA page_size")) {  // a WAL database keeps its page size: match it
    from.Exec(fmt::format("PRAGMA page_size = {}", page));
    from.Exec("VACUUM");
  }
  sqlite3_backup* backup = sqlite3_backup_init(dest.handle(), "main", from.handle(), "main");
  if (!backup) dest.Fail("cannot write the merged database into it");
  int rc = SQLITE_OK;
  for (int attempt = 0; attempt < 600; ++attempt) {
    rc = sqlite3_backup_step(backup, -1);  // every page at once: one write transaction
    if (rc != SQLITE_BUSY && rc != SQLITE_LOCKED) break;
    sqlite3_sleep(100);
  }
  sqlite3_backup_finish(backup);
  if (rc != SQLITE_DONE)
    throw StoreError(fmt::format("{}: cannot write the merged database into it: {}", to, sqlite3_errstr(rc)), rc);
  try {
    dest.Exec("PRAGMA wal_checkpoint(PASSIVE)");  // what no reader holds; the last connection to close does the rest
  } catch (const StoreError&) {
  }
}

// The writer's lock on OUT, taken before OUT is read: of two merges into
// one OUT, the second is refused here, before it has read or written it.
struct OutLock {
  int fd = -1;
  bool created = false;  ///< OUT did not exist: a failed merge removes it again
  bool empty = false;    ///< OUT holds nothing yet (new, or an empty file)
  explicit OutLock(const std::string& path) {
    const bool existed = Exists(path);
    try {
      fd = LockDatabaseFile(path);
    } catch (const StoreError& e) {
      if (std::string(e.what()).find("another studyrun run is writing") == std::string::npos) throw;
      throw StoreError(fmt::format("{}: another studyrun run is writing this database (a run, or another merge); nothing "
                                   "was merged: merge again once it has finished",
                                   path));
    }
    created = !existed;
    struct stat st {};
    empty = fstat(fd, &st) == 0 && st.st_size == 0;
  }
  ~OutLock() {
    if (fd >= 0) close(fd);
  }
  OutLock(const OutLock&) = delete;
  OutLock& operator=(const OutLock&) = delete;
};

// Builds the merged database of `sources` in the new file `temp` and installs it as `output`.
MergeSummary BuildAndInstall(const std::string& output, const std::string& temp, const std::vector<std::string>& sources,
                             bool output_is_source, bool fresh, const std::atomic<bool>* stop) {
  MergeSummary summary;
  ResultStore store(temp);  // the schema and registries, locked for this merge
  Database& db = store.db();
  // Ctrl-C: SQLite calls this every 1000 steps of a statement; nonzero
  // interrupts it (SQLITE_INTERRUPT), and Merge removes the temporary file.
  if (stop)
    sqlite3_progress_handler(
        db.handle(), 1000, [](void* flag) { return static_cast<const std::atomic<bool>*>(flag)->load() ? 1 : 0; },
        const_cast<std::atomic<bool>*>(stop));
  // SQLite attaches outside transactions: one transaction per source. The
  // whole merge is still all or nothing for OUT (it is written at the end),
  // so the temporary file needs no journal, and its hash index is built once
  // at the end (a sort) instead of row by row.
  db.Exec("PRAGMA journal_mode = OFF");
  db.Exec("PRAGMA synchronous = OFF");
  db.Exec("DROP INDEX study_cases_by_hash");
  db.Exec("PRAGMA temp.cache_size = -65536");
  // The sorts (the id map's windows, the hash index at the end) may use a
  // second core: the merge is one process, and those sorts are most of it.
  db.Exec("PRAGMA threads = 2");
  const std::vector<TableCopy> tables = CarriedTables(db);
  // A source registers each plan in plan order, so a plan index that does
  // not grow (in case-id order) starts another plan: a refinement round, whose
  // new cases share plan indexes with the first plan's. Without one in any
  // source, every case is of the study text's one plan and its plan index
  // stands for its hash (the fast path: integers sorted, not hashes).
  std::vector<bool> rounds(sources.size(), false);
  for (size_t source = 0; source < sources.size(); ++source) {
    AttachAsSrc(db, sources[source]);
    rounds[source] = db.QueryInt(
                         "SELECT EXISTS (SELECT 1 FROM src.study_cases a WHERE a.plan_index >= (SELECT b.plan_index FROM"
                         " src.study_cases b WHERE b.case_id > a.case_id ORDER BY b.case_id LIMIT 1))") != 0;
    db.Exec("DETACH src");
  }
  const bool refined = std::find(rounds.begin(), rounds.end(), true) != rounds.end();
  const std::string rank = "CASE o.status WHEN 'done' THEN 0 WHEN 'failed' THEN 1 ELSE 2 END";
  // One copy of each case is kept: done before failed before pending, the
  // first source on a tie. Case ids follow the earliest position of any copy
  // in registration order: the plan it came with (counted in the high bits),
  // then its plan index. The id map is keyed by (source, old id).
  db.Exec("CREATE TEMP TABLE merge_ids (source INTEGER, old_id INTEGER, new_id INTEGER, PRIMARY KEY (source, old_id))"
          " WITHOUT ROWID");
  size_t in_output = 0;  // cases OUT held already (it is source 0)
  if (!refined) {
    // Pass 1, one plan: the position is the plan index, so the best copy of
    // each is kept as the sources come (a later source replaces a copy only
    // when strictly better), in a table keyed by its position; the new ids
    // are then its rows in key order, without a sort (measured on 1M cases
    // from 8 shards: 1.4 s of CPU against 2.3 for appending every copy and
    // choosing with window functions).
    db.Exec("CREATE TEMP TABLE merge_best (position INTEGER PRIMARY KEY, source INTEGER, old_id INTEGER, rank INTEGER)");
    for (size_t source = 0; source < sources.size(); ++source) {
      AttachAsSrc(db, sources[source]);
      Transaction txn(db);
      db.Exec(fmt::format("INSERT INTO temp.merge_best SELECT (1 << 32) + c.plan_index, {0}, c.case_id, {1}"
                          " FROM src.study_cases c LEFT JOIN src.case_results o ON o.case_id = c.case_id WHERE true"
                          " ON CONFLICT (position) DO UPDATE SET source = excluded.source, old_id = excluded.old_id,"
                          " rank = excluded.rank WHERE excluded.rank < rank",
                          source, rank));
      txn.Commit();
      db.Exec("DETACH src");
      if (source == 0 && output_is_source) in_output = static_cast<size_t>(db.QueryInt("SELECT count(*) FROM temp.merge_best"));
    }
    db.Exec("INSERT INTO temp.merge_ids SELECT source, old_id, row_number() OVER (ORDER BY position) FROM temp.merge_best"
            " ORDER BY source, old_id");
    db.Exec("DROP TABLE temp.merge_best");
  } else {
    // Pass 1, several plans: every stored copy of every case, appended (the
    // choice is one sort below), with its position and its hash (the same
    // case may come with several plans).
    db.Exec("CREATE TEMP TABLE merge_cases (hash TEXT, position INTEGER, source INTEGER, old_id INTEGER, rank INTEGER)");
    for (size_t source = 0; source < sources.size(); ++source) {
      AttachAsSrc(db, sources[source]);
      Transaction txn(db);
      if (!rounds[source])
        db.Exec(fmt::format("INSERT INTO temp.merge_cases SELECT c.hash, (1 << 32) + c.plan_index, {0}, c.case_id, {1}"
                            " FROM src.study_cases c LEFT JOIN src.case_results o ON o.case_id = c.case_id",
                            source, rank));
      else
        db.Exec(fmt::format(
            "INSERT INTO temp.merge_cases SELECT g.hash, g.position, {}, g.case_id, {} FROM"
            " (SELECT case_id, hash, (sum(restart) OVER (ORDER BY case_id) << 32) + plan_index AS position FROM"
            "  (SELECT case_id, hash, plan_index,"
            "   CASE WHEN plan_index > lag(plan_index) OVER (ORDER BY case_id) THEN 0 ELSE 1 END AS restart"
            "   FROM src.study_cases)) g LEFT JOIN src.case_results o ON o.case_id = g.case_id",
            source, rank));
      txn.Commit();
      db.Exec("DETACH src");
    }
    db.Exec("INSERT INTO temp.merge_ids SELECT source, old_id, row_number() OVER (ORDER BY first, hash) FROM"
            " (SELECT hash, source, old_id, row_number() OVER w AS copy,"
            "   min(position) OVER (w ROWS BETWEEN UNBOUNDED PRECEDING AND UNBOUNDED FOLLOWING) AS first"
            "  FROM temp.merge_cases WINDOW w AS (PARTITION BY hash ORDER BY rank, source))"
            " WHERE copy = 1 ORDER BY source, old_id");
    if (output_is_source)
      in_output = static_cast<size_t>(db.QueryInt("SELECT count(*) FROM temp.merge_cases WHERE source = 0"));
    db.Exec("DROP TABLE temp.merge_cases");
  }
  summary.cases = static_cast<size_t>(db.QueryInt("SELECT count(*) FROM temp.merge_ids"));
  summary.added = summary.cases - in_output;

  const auto run_columns = Columns(db, "main", "runs");
  std::string run_list, run_values, run_updates;
  for (size_t k = 1; k < run_columns.size(); ++k) {  // all but run_id
    run_list += (k > 1 ? ", " : "") + run_columns[k];
    run_values += (k > 1 ? ", r." : "r.") + run_columns[k];
    run_updates += fmt::format("{}{} = r.{}", k > 1 ? ", " : "", run_columns[k], run_columns[k]);
  }
  // A run is the same run in another database when all that its start wrote
  // is equal; runs equal in all of that (the rounds of a refinement start in
  // one second) are told apart by their order (occurrence).
  const std::vector<std::string> identity_columns = {"study",         "study_file",   "study_hash",  "engine_version",
                                                     "git_revision",  "model_version", "started_at", "jobs",
                                                     "host",          "cases_planned", "shard_index", "shard_count"};
  std::string identity_list, same_run;
  for (const auto& c : identity_columns) {
    identity_list += (identity_list.empty() ? "" : ", ") + c;
    same_run += fmt::format("{0}m.{1} IS r.{1}", same_run.empty() ? "" : " AND ", c);
  }
  same_run += " AND m.occurrence = r.occurrence";
  const std::string numbered = fmt::format("row_number() OVER (PARTITION BY {} ORDER BY run_id) AS occurrence", identity_list);
  std::vector<std::pair<std::string, std::string>> views;
  // Pass 2: every source's runs (once each, however often it is merged) and
  // its rows of the kept cases, table by table.
  for (size_t source = 0; source < sources.size(); ++source) {
    AttachAsSrc(db, sources[source]);
    Transaction txn(db);
    db.Exec("DROP TABLE IF EXISTS temp.src_runs; DROP TABLE IF EXISTS temp.out_runs; DROP TABLE IF EXISTS temp.merge_runs");
    db.Exec(fmt::format("CREATE TEMP TABLE src_runs AS SELECT *, {} FROM src.runs", numbered));
    db.Exec(fmt::format("CREATE TEMP TABLE out_runs AS SELECT run_id, finished_at, {}, {} FROM main.runs", identity_list,
                        numbered));
    db.Exec(fmt::format("INSERT INTO main.runs ({0}) SELECT {1} FROM temp.src_runs r"
                        " WHERE NOT EXISTS (SELECT 1 FROM temp.out_runs m WHERE {2}) ORDER BY r.run_id",
                        run_list, run_values, same_run));
    db.Exec("DROP TABLE temp.out_runs");
    db.Exec(fmt::format("CREATE TEMP TABLE out_runs AS SELECT run_id, finished_at, {}, {} FROM main.runs", identity_list,
                        numbered));
    // A run copied before it had finished (a shard still running) gets its end from a later copy.
    db.Exec(fmt::format("UPDATE main.runs AS o SET {} FROM temp.src_runs r, temp.out_runs m WHERE m.run_id = o.run_id"
                        " AND o.finished_at IS NULL AND r.finished_at IS NOT NULL AND {}",
                        run_updates, same_run));
    db.Exec("CREATE TEMP TABLE merge_runs (old_id INTEGER PRIMARY KEY, new_id INTEGER)");
    db.Exec(fmt::format("INSERT INTO temp.merge_runs SELECT r.run_id, (SELECT m.run_id FROM temp.out_runs m WHERE {})"
                        " FROM temp.src_runs r",
                        same_run));
    CopyModeLists(db);
    for (const auto& table : tables) {
      // An empty table costs a probe per kept case otherwise (the join runs from the id map).
      if (db.QueryInt(fmt::format("SELECT EXISTS (SELECT 1 FROM src.\"{}\")", table.name)) == 0) continue;
      db.Exec(CopySql(table, source));
    }
    CollectChangedViews(db, views);
    txn.Commit();
    db.Exec("DETACH src");
  }
  for (const auto& view : views) db.Exec(fmt::format("DROP VIEW IF EXISTS \"{}\"", view.first));
  for (const auto& view : views) db.Exec(view.second);
  RebuildCasesView(db);
  // The runs still without an end: copied while their shard was running (or killed).
  db.Exec(fmt::format("UPDATE runs SET interrupted = {} WHERE finished_at IS NULL", kCopiedWhileRunning));
  {
    Statement s(db, "SELECT run_id, started_at, coalesce(host, '?'), shard_index, shard_count FROM runs"
                    " WHERE finished_at IS NULL ORDER BY run_id");
    while (s.Step())
      summary.unfinished.push_back(fmt::format("run {}{} (started {} on {})", s.Int(0),
                                               s.Text(4).empty() ? "" : fmt::format(", shard {}/{}", s.Int(3), s.Int(4)),
                                               s.Text(1), s.Text(2)));
  }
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
  // The last moment a Ctrl-C stops the merge: installing OUT is not interrupted.
  sqlite3_progress_handler(db.handle(), 0, nullptr, nullptr);
  if (stop && stop->load()) throw MergeInterrupted("stopped before installing the merged database");
  if (fresh) {
    db.Exec("PRAGMA journal_mode = WAL");  // as every study database
  } else {
    CopyDatabaseInto(db, output);
  }
  return summary;
}

}  // namespace

MergeSummary Merge(const std::string& output, const std::vector<std::string>& shards, const std::atomic<bool>* stop) {
  // Check every input before writing anything.
  if (shards.empty()) throw MergeRefused("merge needs at least one shard database");
  const std::string temp = output + ".merging";
  try {
    CheckDatabasePath(output);
    CheckDatabasePath(temp);
  } catch (const StoreError& e) {
    throw MergeRefused(fmt::format("merge OUT: {}", e.what()));
  }
  struct stat st {};
  if (stat(output.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw MergeRefused(fmt::format("{}: not a file (the merged database OUT is a file, new or a merge of the same study)",
                                   output));
  for (const auto& s : shards) {
    if (!Exists(s)) throw MergeRefused(fmt::format("{}: no such database", s));
    if (SameFile(s, temp))
      throw MergeRefused(fmt::format("{}: the temporary file of a merge into {} (left by one that was killed), not a shard",
                                     s, output));
  }
  const Identity identity = ReadIdentity(shards.front());
  for (size_t k = 1; k < shards.size(); ++k) {
    const Identity other = ReadIdentity(shards[k]);
    if (!(other == identity))
      throw MergeRefused(fmt::format("{}: holds study '{}' of another study text or model version than {} ({}, {})",
                                     shards[k], other.study, shards.front(), other.study_hash.substr(0, 12),
                                     other.model_version));
  }

  // OUT must not change under a run or another merge while this one writes it.
  OutLock lock(output);
  std::vector<std::string> sources;
  if (!lock.empty) {
    const Identity held = ReadIdentity(output);
    if (!(held == identity))
      throw MergeRefused(fmt::format("{}: holds study '{}' of another study text or model version than {} ({}, {})",
                                     shards.front(), identity.study, output, identity.study_hash.substr(0, 12),
                                     identity.model_version));
    sources.push_back(output);
  }
  for (const auto& s : shards) sources.push_back(s);
  RemoveWithCompanions(temp);
  try {
    MergeSummary summary = BuildAndInstall(output, temp, sources, !lock.empty, lock.empty, stop);
    summary.inputs = shards.size();
    if (lock.empty) {
      // OUT was empty: nothing can hold a log of it that is still true, so a
      // -wal/-shm beside it is left from a removed database. The rename is atomic.
      for (const char* suffix : {"-wal", "-shm"}) std::remove((output + suffix).c_str());
      if (std::rename(temp.c_str(), output.c_str()) != 0)
        throw StoreError(fmt::format("{}: cannot replace it with the merged database {}", output, temp));
    } else {
      RemoveWithCompanions(temp);
    }
    return summary;
  } catch (...) {
    RemoveWithCompanions(temp);
    if (lock.created && lock.empty) std::remove(output.c_str());
    if (stop && stop->load())
      throw MergeInterrupted(fmt::format("nothing was merged, {} is as it was", output));
    throw;
  }
}

}  // namespace studyrun::store
