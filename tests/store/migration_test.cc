// The schema steps (schemas/migrations): a database created now and one
// migrated from any earlier step end with the same schema, and the databases
// that earlier releases wrote (tests/fixtures/releases) open, resume without a
// new case and read the same views.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/model/parameters.h"
#include "engine/store/schema.h"
#include "engine/store/sqlite.h"
#include "tests/test_support.h"

namespace studyrun::store {
namespace {

namespace fs = std::filesystem;
using studyrun::testing::RunStudyrun;
using studyrun::testing::TempDir;

const std::string kReleases = STUDYRUN_SOURCE_DIR "/tests/fixtures/releases";

// The schema as lines of text: every object's SQL, every table's and view's
// columns (name, type, not null, default, key) and the two pragmas.
std::vector<std::string> SchemaOf(Database& db) {
  std::vector<std::string> out;
  Statement objects(db, "SELECT type, name, tbl_name, coalesce(sql, '') FROM sqlite_master ORDER BY type, name");
  while (objects.Step())
    out.push_back(objects.Text(0) + " " + objects.Text(1) + " on " + objects.Text(2) + ": " + objects.Text(3));
  Statement columns(db,
                    "SELECT m.name, p.cid, p.name, p.type, p.\"notnull\", coalesce(p.dflt_value, '-'), p.pk "
                    "FROM sqlite_master m, pragma_table_info(m.name) p WHERE m.type IN ('table', 'view') "
                    "ORDER BY m.name, p.cid");
  while (columns.Step())
    out.push_back(fmt::format("column {}.{} {} {} {} notnull={} pk={}", columns.Text(0), columns.Int(1), columns.Text(2),
                              columns.Text(3), columns.Text(5), columns.Int(4), columns.Int(6)));
  out.push_back(fmt::format("user_version {}", db.QueryInt("PRAGMA user_version")));
  out.push_back(fmt::format("application_id {}", db.QueryInt("PRAGMA application_id")));
  return out;
}
std::vector<std::string> SchemaOf(const std::string& path) {
  Database db(path, Database::Mode::kReadOnly);
  return SchemaOf(db);
}

// The first difference of two schemas, for the failure message.
std::string FirstDifference(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  for (size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string x = i < a.size() ? a[i] : "(none)", y = i < b.size() ? b[i] : "(none)";
    if (x != y) return "fresh:    " + x + "\nmigrated: " + y;
  }
  return "";
}

// A database at version `steps` as this studyrun's first `steps` steps leave it.
void CreateAtStep(Database& db, int steps) {
  for (int v = 0; v < steps; ++v) db.Exec(SchemaSteps()[v].sql);
  db.Exec(fmt::format("PRAGMA user_version = {}", steps));
}

TEST(SchemaSteps, AreTheFilesOfSchemasMigrationsInOrder) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(STUDYRUN_SOURCE_DIR "/schemas/migrations"))
    if (entry.path().extension() == ".sql") files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(static_cast<int>(files.size()), kSchemaVersion);
  for (int v = 0; v < kSchemaVersion; ++v) {
    EXPECT_EQ(SchemaSteps()[v].file, files[v]);
    EXPECT_EQ(files[v].substr(0, 4), fmt::format("{:03d}-", v + 1));
    std::ifstream in(STUDYRUN_SOURCE_DIR "/schemas/migrations/" + files[v], std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(SchemaSteps()[v].sql, text.str()) << files[v] << " is embedded as it is in the source tree";
  }
  EXPECT_STREQ(ResultsSchemaSql(), SchemaSteps()[0].sql);
}

// Frozen: no step is generated from the engine's live registry, so the text
// names each of its columns. Every model parameter's column is added by one step.
TEST(SchemaSteps, EveryModelParameterHasTheColumnOfOneStep) {
  const std::regex added(R"(ALTER TABLE study_cases ADD COLUMN ([a-z_0-9]+))");
  std::map<std::string, int> step_of;
  for (int v = 1; v < kSchemaVersion; ++v) {
    const std::string sql = SchemaSteps()[v].sql;
    for (auto m = std::sregex_iterator(sql.begin(), sql.end(), added); m != std::sregex_iterator(); ++m)
      EXPECT_TRUE(step_of.emplace((*m)[1].str(), v + 1).second) << (*m)[1].str() << " added twice";
  }
  const std::string first = SchemaSteps()[0].sql;
  for (const auto& spec : model::ModelParameters()) {
    const std::string column = model::ColumnName(spec);
    const bool in_first = std::regex_search(first, std::regex("\\n  " + column + " +[A-Z]+"));
    EXPECT_TRUE(in_first != (step_of.count(column) == 1)) << column << ": in step 1 or added by exactly one later step";
  }
  const std::string dir = TempDir("schema-steps");
  {
    Database db(dir + "/t.db", Database::Mode::kReadWriteCreate);
    EnsureSchema(db);
    EXPECT_TRUE(MissingParameterColumns(db).empty());
  }
  fs::remove_all(dir);
}

// The brief of the runner: from every earlier step (as this studyrun's own
// steps leave a database) to the schema of a database created now.
TEST(SchemaSteps, AFreshDatabaseAndOneMigratedFromEveryEarlierStepEndAlike) {
  const std::string dir = TempDir("schema-steps");
  {
    Database fresh(dir + "/fresh.db", Database::Mode::kReadWriteCreate);
    EnsureSchema(fresh);
    const auto expected = SchemaOf(fresh);
    for (int step = 1; step < kSchemaVersion; ++step) {
      SCOPED_TRACE(fmt::format("from step {}", step));
      Database db(fmt::format("{}/step{}.db", dir, step), Database::Mode::kReadWriteCreate);
      CreateAtStep(db, step);
      EnsureSchema(db);
      const auto migrated = SchemaOf(db);
      EXPECT_EQ(migrated, expected) << FirstDifference(expected, migrated);
    }
  }
  fs::remove_all(dir);
}

// A parameter whose column no step adds is refused with its name, and the
// migration leaves the database as it was (one transaction).
TEST(SchemaSteps, AParameterWithoutAColumnIsRefusedAndNothingIsMigrated) {
  const std::string dir = TempDir("schema-steps");
  {
    Database db(dir + "/t.db", Database::Mode::kReadWriteCreate);
    CreateAtStep(db, 5);
    // As if step 5 had not added the gyroscopic flag (so no step does); the
    // views go first, as SQLite checks them when a column is dropped.
    std::vector<std::string> views;
    {
      Statement s(db, "SELECT name FROM sqlite_master WHERE type = 'view'");
      while (s.Step()) views.push_back(s.Text(0));
    }
    for (const auto& view : views) db.Exec("DROP VIEW " + view);
    db.Exec("ALTER TABLE study_cases DROP COLUMN rotor_gyroscopic");
    const auto before = SchemaOf(db);
    try {
      EnsureSchema(db);
      ADD_FAILURE() << "a schema without rotor_gyroscopic was accepted";
    } catch (const std::logic_error& e) {
      EXPECT_NE(std::string(e.what()).find("no column rotor_gyroscopic of"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("schemas/migrations/README.md"), std::string::npos) << e.what();
    }
    EXPECT_EQ(SchemaOf(db), before);  // still step 5, without step 6's columns
    EXPECT_EQ(db.QueryInt("PRAGMA user_version"), 5);
  }
  fs::remove_all(dir);
}

// Step 7 rebuilds whirl_mode_rows (the `mixed` whirl, log_decrement): rows
// stored before keep every value and gain delta = 2 pi zeta / sqrt(1 - zeta^2).
TEST(SchemaSteps, StepSevenKeepsTheStoredModesAndGivesThemTheirLogDecrement) {
  const std::string dir = TempDir("schema-steps");
  {
    Database db(dir + "/t.db", Database::Mode::kReadWriteCreate);
    CreateAtStep(db, 6);
    db.Exec("INSERT INTO study_cases (case_id, study, hash, plan_index) VALUES (1, 's', 'a', 0)");
    db.Exec("INSERT INTO whirl_mode_rows (case_id, speed_rpm, whirl, k, frequency_hz, damping_ratio) VALUES"
            " (1, 0, 'forward', 1, 20.5, 0.01), (1, 0, 'backward', 1, 20.5, 0.1)");
    EnsureSchema(db);
    EXPECT_EQ(db.QueryInt("SELECT count(*) FROM all_modes"), 2);
    EXPECT_EQ(db.QueryInt("SELECT count(*) FROM all_modes WHERE frequency_hz = 20.5"), 2);
    EXPECT_EQ(db.QueryInt("SELECT count(*) FROM all_modes WHERE whirl = 'backward' AND "
                          "abs(log_decrement - 0.6314838833996552) < 1e-15"),
              1);
    db.Exec("INSERT INTO whirl_mode_rows (case_id, speed_rpm, whirl, k, frequency_hz, damping_ratio) VALUES"
            " (1, 0, 'mixed', 1, 30, 0.01)");  // the wider CHECK
    EXPECT_THROW(db.Exec("INSERT INTO whirl_mode_rows (case_id, speed_rpm, whirl, k, frequency_hz, damping_ratio)"
                         " VALUES (1, 0, 'sideways', 1, 30, 0.01)"),
                 std::exception);
  }
  fs::remove_all(dir);
}

// Step 6's data move: a case stored before with a stator mass becomes a point-mass stator.
TEST(SchemaSteps, StepSixMakesAStoredStatorMassAPointMassStator) {
  const std::string dir = TempDir("schema-steps");
  {
    Database db(dir + "/t.db", Database::Mode::kReadWriteCreate);
    CreateAtStep(db, 5);
    db.Exec("INSERT INTO study_cases (case_id, study, hash, plan_index, stator_mass) VALUES (1, 's', 'a', 0, 139),"
            " (2, 's', 'b', 1, 0)");
    EnsureSchema(db);
    EXPECT_EQ(db.QueryInt("SELECT count(*) FROM study_cases WHERE stator_type = 'point_mass' AND case_id = 1"), 1);
    EXPECT_EQ(db.QueryInt("SELECT count(*) FROM all_cases WHERE stator_type IS NULL AND case_id = 2"), 1);
  }
  fs::remove_all(dir);
}

// Step 6 writes its own `cases`; the runner's rebuild after the last step
// brings back the columns of the database's record axes and swept settings.
TEST(SchemaSteps, MigratingKeepsTheAxisColumnsOfCases) {
  const std::string dir = TempDir("schema-steps");
  {
    Database db(dir + "/t.db", Database::Mode::kReadWriteCreate);
    CreateAtStep(db, 5);
    db.Exec("INSERT INTO record_axes (column_name, path, list_column, json_path) VALUES"
            " ('rotor_disks_0_mass', 'model.rotor.disks[0].mass', 'rotor_disks', '$[0].mass');"
            "INSERT INTO setting_axes (column_name, path) VALUES"
            " ('transient_initial_eccentricity', 'analyses.transient.initial.eccentricity');");
    RebuildCasesView(db);
    EnsureSchema(db);
    std::vector<std::string> columns;
    Statement s(db, "SELECT name FROM pragma_table_info('cases')");
    while (s.Step()) columns.push_back(s.Text(0));
    for (const char* c : {"rotor_disks_0_mass", "transient_initial_eccentricity", "stator_type", "rotor_gyroscopic"})
      EXPECT_TRUE(std::find(columns.begin(), columns.end(), c) != columns.end()) << c;
  }
  fs::remove_all(dir);
}

// A view's rows as scripts/dump-views prints them: the header, then the rows sorted.
struct ViewDump {
  std::string header;
  std::vector<std::string> rows;
};
std::map<std::string, ViewDump> ReadDump(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, ViewDump> views;
  ViewDump* current = nullptr;
  bool header = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("== ", 0) == 0) {
      current = &views[line.substr(3)];
      header = true;
    } else if (current && header) {
      current->header = line;
      header = false;
    } else if (current) {
      current->rows.push_back(line);
    }
  }
  return views;
}
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

struct ReleaseFixture {
  std::string name;  ///< step4-314806c
  int step;
};
std::vector<ReleaseFixture> ReleaseFixtures() {
  std::vector<ReleaseFixture> out;
  const std::regex form(R"(step([0-9]+)-([0-9a-f]+))");
  for (const auto& entry : fs::directory_iterator(kReleases)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && std::regex_match(name, m, form)) out.push_back({name, std::stoi(m[1].str())});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

TEST(ReleaseDatabases, CoverEveryEarlierStep) {
  std::vector<int> steps;
  for (const auto& f : ReleaseFixtures()) steps.push_back(f.step);
  for (int step = 1; step < kSchemaVersion; ++step)
    EXPECT_TRUE(std::find(steps.begin(), steps.end(), step) != steps.end())
        << "no database of step " << step << " in tests/fixtures/releases (its README says how to add one)";
}

// Each release's database: opened by a run of its study (migrated), which
// finds every case done; its views then give the rows that release read
// (every column it had, each value the same), and its schema is a fresh one's.
TEST(ReleaseDatabases, OpenResumeWithNoNewCaseAndReadTheSameViews) {
  const std::string dir = TempDir("releases");
  fs::copy_file(kReleases + "/schema-fixture.yaml", dir + "/schema-fixture.yaml");
  {
    const auto fresh = RunStudyrun("run schema-fixture.yaml --db fresh.db --quiet", dir);
    ASSERT_EQ(fresh.exit_code, 0) << fresh.output;
  }
  const auto expected_schema = SchemaOf(dir + "/fresh.db");
  const auto fixtures = ReleaseFixtures();
  ASSERT_FALSE(fixtures.empty());
  for (const auto& fixture : fixtures) {
    SCOPED_TRACE(fixture.name);
    const std::string db = fixture.name + ".db";
    fs::copy_file(kReleases + "/" + fixture.name + "/schema-fixture.db", dir + "/" + db);
    std::vector<std::string> hashes;
    {
      Database old(dir + "/" + db, Database::Mode::kReadOnly);
      ASSERT_EQ(old.QueryInt("PRAGMA user_version"), fixture.step);
      Statement s(old, "SELECT hash FROM study_cases ORDER BY case_id");
      while (s.Step()) hashes.push_back(s.Text(0));
    }
    ASSERT_EQ(hashes.size(), 2u);

    const auto run = RunStudyrun("run schema-fixture.yaml --db " + db, dir);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("2 cases planned, 2 already done, 0 run (0 failed)"), std::string::npos) << run.output;
    {
      Database now(dir + "/" + db, Database::Mode::kReadOnly);
      std::vector<std::string> after;
      Statement s(now, "SELECT hash FROM study_cases ORDER BY case_id");
      while (s.Step()) after.push_back(s.Text(0));
      EXPECT_EQ(after, hashes) << "no new case, none changed";
    }
    const auto migrated_schema = SchemaOf(dir + "/" + db);
    EXPECT_EQ(migrated_schema, expected_schema) << FirstDifference(expected_schema, migrated_schema);

    for (const auto& [view, dump] : ReadDump(kReleases + "/" + fixture.name + "/views.txt")) {
      SCOPED_TRACE(view);
      const auto query = RunStudyrun("query " + db + " \"SELECT " + std::regex_replace(dump.header, std::regex(","), ", ") +
                                         " FROM " + view + "\" --csv",
                                     dir);
      ASSERT_EQ(query.exit_code, 0) << query.output;
      auto lines = Lines(query.output);
      ASSERT_FALSE(lines.empty());
      EXPECT_EQ(lines.front(), dump.header);
      std::vector<std::string> rows(lines.begin() + 1, lines.end());
      auto expected = dump.rows;  // sorted by the shell's locale there
      std::sort(rows.begin(), rows.end());
      std::sort(expected.begin(), expected.end());
      EXPECT_EQ(rows, expected);
    }
  }
  fs::remove_all(dir);
}

// status only reads (it never migrates): on a database of an older step it
// says so and names the command that brings it up to date, never an SQL error
// about a view that step did not have; the file is left as it was.
TEST(ReleaseDatabases, StatusOfAnOlderDatabaseSaysRunBringsItUpToDate) {
  const std::string dir = TempDir("older-status");
  for (const auto& fixture : ReleaseFixtures()) {
    if (fixture.step >= kSchemaVersion) continue;
    SCOPED_TRACE(fixture.name);
    const std::string db = fixture.name + ".db";
    fs::copy_file(kReleases + "/" + fixture.name + "/schema-fixture.db", dir + "/" + db);
    const auto before = SchemaOf(dir + "/" + db);
    const auto r = RunStudyrun("status " + db, dir);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_EQ(r.output.find("SQL error"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(fmt::format("{}: a database of schema step {}, older than this studyrun's {}", db,
                                        fixture.step, kSchemaVersion)),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("studyrun run STUDY.yaml --db " + db + " brings it up to date"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
    EXPECT_EQ(SchemaOf(dir + "/" + db), before) << "status changes nothing";
  }
  fs::remove_all(dir);
}

// A database of an older release is in rollback-journal mode until a run
// migrates it: a reader holding it (a sqlite3 shell, an unfinished query)
// blocks that run's write. After SQLite's 10 s wait the run refuses (exit 3)
// saying another program holds the file and to close it, with nothing
// written; once the reader is gone the run migrates it.
TEST(ReleaseDatabases, AReaderHoldingAnOlderDatabaseIsNamedAsWhyTheRunWaitedAndStopped) {
  const std::string dir = TempDir("older-reader");
  fs::copy_file(kReleases + "/schema-fixture.yaml", dir + "/schema-fixture.yaml");
  fs::copy_file(kReleases + "/step5-21c0252/schema-fixture.db", dir + "/old.db");
  {
    Database reader(dir + "/old.db", Database::Mode::kReadOnly);
    Statement held(reader, "SELECT hash FROM study_cases");
    ASSERT_TRUE(held.Step());  // an open read transaction: the file's shared lock
    const auto r = RunStudyrun("run schema-fixture.yaml --db old.db --quiet", dir);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("error: old.db: SQL error: database is locked (another program has held the file for 10 s, "
                            "a sqlite3 shell or a query still reading it: close it and run again)"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(reader.QueryInt("PRAGMA user_version"), 5) << "nothing migrated";
  }
  const auto again = RunStudyrun("run schema-fixture.yaml --db old.db --quiet", dir);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace studyrun::store
