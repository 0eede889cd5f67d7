// studyrun merge, attacked (issue 19): a refined database (several cases of
// one plan index) keeps every case, every table of the schema and its
// boundaries; sensitivity results survive merging again; a reader holding
// OUT's -wal/-shm never sees stale frames; of two merges into a new OUT one
// wins and the other is refused untouched; names that are no file are
// refused; a failed merge removes its temporary file; a shard copied while
// running says so; status names missing shards; a shard of two study texts
// gets the remedy.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/store/sqlite.h"
#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::QueryCount;
using testing::RunShell;
using testing::RunStudyrun;
using testing::WriteFile;
namespace fs = std::filesystem;

class MergeHardening : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::TempDir("merge-hardening"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return dir_ + "/" + name; }
  std::string dir_;
};

// Every table of a database, rows sorted, values exact (and with `schema`,
// every view's definition): two databases hold the same data when these are equal.
std::string Tables(const std::string& path, bool schema = false) {
  store::Database db(path, store::Database::Mode::kReadOnly);
  std::string views;
  if (schema) {
    store::Statement s(db, "SELECT name, sql FROM sqlite_master WHERE type = 'view' ORDER BY name");
    while (s.Step()) views += "view " + s.Text(0) + ": " + s.Text(1) + "\n";
  }
  std::vector<std::string> names;
  {
    store::Statement s(db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
    while (s.Step()) names.push_back(s.Text(0));
  }
  std::string out;
  for (const auto& name : names) {
    store::Statement s(db, "SELECT * FROM \"" + name + "\"");
    std::vector<std::string> rows;
    while (s.Step()) {
      std::string row;
      for (int i = 0; i < s.ColumnCount(); ++i) {
        switch (s.ColumnKind(i)) {
          case store::Statement::Kind::kNull: row += "NULL"; break;
          case store::Statement::Kind::kInteger: row += std::to_string(s.Int(i)); break;
          case store::Statement::Kind::kReal: row += fmt::format("{:.17g}", s.Double(i)); break;
          default: row += "'" + s.Text(i) + "'";
        }
        row += "|";
      }
      rows.push_back(row);
    }
    std::sort(rows.begin(), rows.end());
    out += "== " + name + " (" + std::to_string(rows.size()) + ")\n";
    for (const auto& r : rows) out += r + "\n";
  }
  return views + out;
}

// The issue's model-axis refinement: 8 grid points, 26 cases once refined
// (the new friction values of each round reuse the plan indexes of the first).
const std::string kRefined = "study: jeff\n" + testing::PaperJeffcottModelYaml() + R"(analyses:
  analytic: {max_frequency_hz: 20}
sweep:
  grid:
    model.stator.mass: [100, 200]
    model.contact.friction: [0.001, 0.01, 0.1, 0.3]
  refine: {axis: model.contact.friction, tolerance: 1.0e-4, max_runs: 40}
)";

// The issue's 18-case Jeffcott grid.
const std::string kJeff = "study: jeff\n" + testing::PaperJeffcottModelYaml() + R"(analyses:
  analytic: {max_frequency_hz: 20}
sweep:
  grid:
    model.stator.mass: {linspace: [50, 300, 6]}
    model.contact.friction: [0.1, 0.2, 0.3]
)";

TEST_F(MergeHardening, ARefinedDatabaseKeepsEveryCaseEveryTableAndItsBoundaries) {
  WriteFile(Path("jeff.yaml"), kRefined);
  ASSERT_EQ(RunStudyrun("run jeff.yaml --db a.db --quiet", dir_).exit_code, 0);
  ASSERT_EQ(QueryCount(Path("a.db"), "SELECT count(*) FROM study_cases"), 26);
  ASSERT_GT(QueryCount(Path("a.db"), "SELECT count(*) FROM regime_boundaries"), 0);
  const auto merged = RunStudyrun("merge b.db a.db", dir_);
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_NE(merged.output.find("26 cases, 26 new"), std::string::npos) << merged.output;
  EXPECT_EQ(Tables(Path("b.db"), true), Tables(Path("a.db"), true));
  EXPECT_EQ(QueryCount(Path("b.db"), "SELECT count(*) FROM regime_boundaries WHERE within_tolerance IS NOT NULL"),
            QueryCount(Path("a.db"), "SELECT count(*) FROM regime_boundaries"));
  // Merging it again, or into itself, changes nothing.
  ASSERT_EQ(RunStudyrun("merge b.db a.db", dir_).exit_code, 0);
  EXPECT_EQ(Tables(Path("b.db"), true), Tables(Path("a.db"), true));

  // Every table of the schema is carried: one synthetic row in each table the
  // study left empty (a table added to the schema later included), merged
  // into a new OUT, arrives unchanged. The registries are rebuilt (equal).
  {
    store::Database db(Path("a.db"), store::Database::Mode::kReadWriteCreate);
    std::vector<std::string> empty;
    {
      store::Statement s(db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
      while (s.Step())
        if (db.QueryInt("SELECT NOT EXISTS (SELECT 1 FROM \"" + s.Text(0) + "\")")) empty.push_back(s.Text(0));
    }
    ASSERT_FALSE(empty.empty());
    for (const auto& table : empty) {
      std::string columns, values;
      store::Statement c(db, "SELECT name, type FROM pragma_table_info('" + table + "') ORDER BY cid");
      while (c.Step()) {
        const std::string name = c.Text(0), type = c.Text(1);
        std::string value = type == "INTEGER" ? "7" : type == "REAL" ? "0.5" : "'synthetic_" + name + "'";
        if (name == "case_id") value = "3";
        if (name == "run_id" || name == "planned_by") value = "1";
        if (name == "status") value = "'done'";      // the schema's CHECKs
        if (name == "whirl") value = "'backward'";
        if (table == "record_axes" && name == "list_column") value = "'rotor_disks'";
        if (table == "record_axes" && name == "json_path") value = "'$[0].mass'";
        columns += (columns.empty() ? "" : ", ") + name;
        values += (values.empty() ? "" : ", ") + value;
      }
      db.Exec("INSERT INTO \"" + table + "\" (" + columns + ") VALUES (" + values + ")");
    }
  }
  ASSERT_EQ(RunStudyrun("merge c.db a.db", dir_).exit_code, 0);
  EXPECT_EQ(Tables(Path("c.db")), Tables(Path("a.db")));
}

const std::string kSaltelli = "study: sens\n" + testing::PaperJeffcottModelYaml() + R"(analyses:
  analytic: {max_frequency_hz: 30}
sweep:
  sample:
    method: saltelli
    count: 32
    seed: 3
    axes:
      model.contact.friction: {range: [0.3, 0.5]}
      model.stator.stiffness: {range: [2.0e6, 5.0e6]}
)";

TEST_F(MergeHardening, SensitivityResultsOfTheOutputSurviveMergingAgain) {
  WriteFile(Path("s.yaml"), kSaltelli);
  for (const char* k : {"1", "2"})
    ASSERT_EQ(RunStudyrun(std::string("run s.yaml --shard ") + k + "/2 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge out.db sens-shard-1-of-2.db sens-shard-2-of-2.db", dir_).exit_code, 0);
  const auto sensitivity = RunStudyrun("sensitivity out.db --output whip.whip_hz", dir_);
  ASSERT_EQ(sensitivity.exit_code, 0) << sensitivity.output;
  const std::string rows = "SELECT count(*) FROM sensitivity WHERE output = 'whip.whip_hz'";
  ASSERT_EQ(QueryCount(Path("out.db"), rows), 2);
  const std::string before = Tables(Path("out.db"));
  ASSERT_EQ(RunStudyrun("merge out.db sens-shard-2-of-2.db", dir_).exit_code, 0);
  EXPECT_EQ(QueryCount(Path("out.db"), rows), 2);
  EXPECT_EQ(Tables(Path("out.db")), before);
}

TEST_F(MergeHardening, AReaderHoldingTheOutputsLogSeesTheMergedDatabaseNotStaleFrames) {
  WriteFile(Path("jeff.yaml"), kJeff);
  for (const char* k : {"1", "2", "3"})
    ASSERT_EQ(RunStudyrun(std::string("run jeff.yaml --shard ") + k + "/3 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge out.db jeff-shard-1-of-3.db", dir_).exit_code, 0);
  // A reader keeps out.db open (and with it out.db-wal and -shm) while a
  // write leaves frames in the log, as a query beside a run does.
  store::Database reader(Path("out.db"), store::Database::Mode::kReadOnly);
  ASSERT_EQ(reader.QueryInt("SELECT count(*) FROM cases WHERE status = 'done'"), 6);
  {
    store::Database writer(Path("out.db"), store::Database::Mode::kReadWriteCreate);
    writer.Exec("UPDATE runs SET jobs = jobs");
  }
  ASSERT_TRUE(fs::exists(Path("out.db-wal")));
  const auto merged = RunStudyrun("merge out.db jeff-shard-2-of-3.db jeff-shard-3-of-3.db", dir_);
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  // A new connection (another process) and the reader itself see all 18.
  const auto status = RunStudyrun("status out.db", dir_);
  EXPECT_NE(status.output.find("done 18\n"), std::string::npos) << status.output;
  EXPECT_EQ(QueryCount(Path("out.db"), "SELECT count(*) FROM runs"), 3);
  EXPECT_EQ(QueryCount(Path("out.db"), "SELECT count(*) FROM study_cases"), 18);
  EXPECT_EQ(reader.QueryInt("SELECT count(*) FROM cases WHERE status = 'done'"), 18);
  EXPECT_EQ(RunStudyrun("query out.db 'PRAGMA integrity_check' --csv", dir_).output.find("ok"), 16u);
}

TEST_F(MergeHardening, OfTwoMergesIntoANewOutputOneWinsAndTheOtherIsRefusedUntouched) {
  // Shards big enough that the two merges overlap.
  WriteFile(Path("s.yaml"), "study: big\n" + testing::SimpleShaftModelYaml() +
                                "analyses:\n  analytic:\n    max_frequency_hz: 50\n    curve_points: 20\nsweep:\n  grid:\n"
                                "    model.rotor.contact_location: {linspace: [1, 11, 1000]}\n"
                                "    model.contact.friction: [0.2, 0.3]\n");
  for (const char* k : {"1", "2"})
    ASSERT_EQ(RunStudyrun(std::string("run s.yaml --shard ") + k + "/2 --quiet", dir_).exit_code, 0);
  for (int attempt = 0; attempt < 3; ++attempt) {
    fs::remove(Path("out.db"));
    const auto r = RunShell(
        "\"$STUDYRUN\" merge out.db big-shard-1-of-2.db > one.txt 2>&1 & a=$!; "
        "\"$STUDYRUN\" merge out.db big-shard-2-of-2.db > two.txt 2>&1 & b=$!; "
        "wait $a; echo \"one $?\"; wait $b; echo \"two $?\"",
        dir_);
    const bool one = r.output.find("one 0") != std::string::npos, two = r.output.find("two 0") != std::string::npos;
    const int64_t cases = QueryCount(Path("out.db"), "SELECT count(*) FROM study_cases");
    if (one && two) {  // one after the other: the second merged into the first's output
      EXPECT_EQ(cases, 2000) << r.output;
      continue;
    }
    ASSERT_TRUE(one || two) << r.output;
    EXPECT_NE(r.output.find(one ? "two 3" : "one 3"), std::string::npos) << r.output;
    const auto loser = RunShell(std::string("cat ") + (one ? "two.txt" : "one.txt"), dir_).output;
    EXPECT_NE(loser.find("another studyrun"), std::string::npos) << loser;
    EXPECT_EQ(loser.find("new ->"), std::string::npos) << loser;
    EXPECT_EQ(cases, 1000);  // the winner's shard
    EXPECT_EQ(QueryCount(Path("out.db"), "SELECT count(*) FROM runs"), 1);
    EXPECT_FALSE(fs::exists(Path("out.db.merging")));
  }
}

TEST_F(MergeHardening, AMergeKilledAtAnyMomentLeavesTheOutputOldOrNewAndReadable) {
  WriteFile(Path("s.yaml"), "study: big\n" + testing::SimpleShaftModelYaml() +
                                "analyses:\n  analytic:\n    max_frequency_hz: 50\n    curve_points: 20\nsweep:\n  grid:\n"
                                "    model.rotor.contact_location: {linspace: [1, 11, 1000]}\n"
                                "    model.contact.friction: [0.2, 0.3]\n");
  for (const char* k : {"1", "2"})
    ASSERT_EQ(RunStudyrun(std::string("run s.yaml --shard ") + k + "/2 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge out.db big-shard-1-of-2.db", dir_).exit_code, 0);
  // A reader holds out.db throughout, as a query beside the merge would.
  store::Database reader(Path("out.db"), store::Database::Mode::kReadOnly);
  for (const char* delay : {"0.05", "0.2", "0.4", "0.6", "0.8", "1.0"}) {
    const auto killed = RunShell(std::string("\"$STUDYRUN\" merge out.db big-shard-2-of-2.db & p=$!; sleep ") + delay +
                                     "; kill -9 $p; wait $p; echo \"exit $?\"",
                                 dir_);
    const int64_t cases = QueryCount(Path("out.db"), "SELECT count(*) FROM cases WHERE status = 'done'");
    EXPECT_TRUE(cases == 1000 || cases == 2000) << delay << " s: " << cases << "\n" << killed.output;
    EXPECT_EQ(RunStudyrun("query out.db 'PRAGMA integrity_check' --csv", dir_).output.find("ok"), 16u) << delay;
    const int64_t seen = reader.QueryInt("SELECT count(*) FROM cases");
    EXPECT_TRUE(seen == 1000 || seen == 2000) << seen;
    if (cases == 2000) break;  // the merge finished before the kill
    ASSERT_EQ(QueryCount(Path("out.db"), "SELECT count(*) FROM runs"), 1);
  }
  ASSERT_EQ(RunStudyrun("merge out.db big-shard-2-of-2.db", dir_).exit_code, 0);
  EXPECT_EQ(QueryCount(Path("out.db"), "SELECT count(*) FROM cases WHERE status = 'done'"), 2000);
  EXPECT_EQ(reader.QueryInt("SELECT count(*) FROM cases"), 2000);
  EXPECT_FALSE(fs::exists(Path("out.db.merging")));
}

TEST_F(MergeHardening, NamesThatAreNoFileAreRefusedAndAFailedMergeRemovesItsTemporaryFile) {
  WriteFile(Path("s.yaml"), "study: big\n" + testing::SimpleShaftModelYaml() +
                                "analyses:\n  analytic:\n    max_frequency_hz: 50\n    curve_points: 20\nsweep:\n  grid:\n"
                                "    model.rotor.contact_location: {linspace: [1, 11, 300]}\n");
  ASSERT_EQ(RunStudyrun("run s.yaml --shard 1/1 --db s.db --quiet", dir_).exit_code, 0);
  fs::create_directory(Path("folder"));
  for (const char* bad : {"''", "':memory:'", "folder"}) {
    const auto r = RunStudyrun(std::string("merge ") + bad + " s.db", dir_);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("error: "), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("new ->"), std::string::npos) << r.output;
  }
  for (const auto& entry : fs::directory_iterator(dir_)) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "s.yaml" || name == "s.db" || name == "folder") << name << " was written";
  }
  // A killed merge's temporary file is no shard (the next merge removes it).
  fs::copy_file(Path("s.db"), Path("out.db.merging"));
  const auto temp = RunStudyrun("merge out.db out.db.merging", dir_);
  EXPECT_EQ(temp.exit_code, 2) << temp.output;
  EXPECT_TRUE(fs::exists(Path("out.db.merging")));
  EXPECT_FALSE(fs::exists(Path("out.db")));
  fs::remove(Path("out.db.merging"));
  // A disk that fills up (a file size limit: writes fail with EFBIG) fails
  // the merge (exit 3) and leaves neither the temporary file nor a new OUT.
  const auto full = RunShell("(trap '' XFSZ; ulimit -f 600; \"$STUDYRUN\" merge out.db s.db); echo \"exit $?\"", dir_);
  EXPECT_NE(full.output.find("exit 3"), std::string::npos) << full.output;
  EXPECT_FALSE(fs::exists(Path("out.db.merging")));
  EXPECT_FALSE(fs::exists(Path("out.db")));
  // Into an existing OUT: OUT is left as it was.
  ASSERT_EQ(RunStudyrun("merge out.db s.db", dir_).exit_code, 0);
  const std::string before = Tables(Path("out.db"));
  const auto again = RunShell("(trap '' XFSZ; ulimit -f 600; \"$STUDYRUN\" merge out.db s.db); echo \"exit $?\"", dir_);
  EXPECT_NE(again.output.find("exit 3"), std::string::npos) << again.output;
  EXPECT_FALSE(fs::exists(Path("out.db.merging")));
  EXPECT_EQ(Tables(Path("out.db")), before);
}

TEST_F(MergeHardening, AShardCopiedWhileRunningIsSaidSoAndGetsItsEndFromTheNextMerge) {
  WriteFile(Path("jeff.yaml"), kJeff);
  for (const char* k : {"1", "2"})
    ASSERT_EQ(RunStudyrun(std::string("run jeff.yaml --shard ") + k + "/2 --quiet", dir_).exit_code, 0);
  // Shard 2 as a reader sees it while it runs: its run row has no end yet.
  fs::copy_file(Path("jeff-shard-2-of-2.db"), Path("running.db"));
  {
    store::Database db(Path("running.db"), store::Database::Mode::kReadWriteCreate);
    db.Exec("UPDATE runs SET finished_at = NULL, cases_run = NULL, cases_failed = NULL");
  }
  const auto merged = RunStudyrun("merge out.db jeff-shard-1-of-2.db running.db", dir_);
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_NE(merged.output.find("note: run 2, shard 2/2"), std::string::npos) << merged.output;
  EXPECT_NE(merged.output.find("had not finished when it was copied"), std::string::npos) << merged.output;
  auto status = RunStudyrun("status out.db", dir_);
  EXPECT_NE(status.output.find("copied while running"), std::string::npos) << status.output;
  // Once it has finished, merging it again records its end.
  ASSERT_EQ(RunStudyrun("merge out.db jeff-shard-2-of-2.db", dir_).exit_code, 0);
  status = RunStudyrun("status out.db", dir_);
  EXPECT_EQ(status.output.find("copied while running"), std::string::npos) << status.output;
  EXPECT_EQ(QueryCount(Path("out.db"), "SELECT count(*) FROM runs WHERE finished_at IS NULL"), 0);
  EXPECT_EQ(QueryCount(Path("out.db"), "SELECT count(*) FROM runs"), 2);
}

TEST_F(MergeHardening, StatusOfAMergeOfSomeShardsNamesTheMissingOnes) {
  WriteFile(Path("jeff.yaml"), kJeff);
  ASSERT_EQ(RunStudyrun("run jeff.yaml --shard 1/3 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge out.db jeff-shard-1-of-3.db", dir_).exit_code, 0);
  auto status = RunStudyrun("status out.db", dir_);
  EXPECT_NE(status.output.find("pending 0\n"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("shards 1 of 3 of study jeff are here, 2 missing (2-3)"), std::string::npos)
      << status.output;
  ASSERT_EQ(RunStudyrun("run jeff.yaml --shard 3/3 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("run jeff.yaml --shard 2/3 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge out.db jeff-shard-3-of-3.db jeff-shard-2-of-3.db", dir_).exit_code, 0);
  status = RunStudyrun("status out.db", dir_);
  EXPECT_EQ(status.output.find("missing"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("done 18\n"), std::string::npos) << status.output;
}

TEST_F(MergeHardening, AShardOfTwoStudyTextsIsRefusedWithTheRemedy) {
  // A resubmit after editing only the description: the shard database gets a
  // second study text (the same cases).
  WriteFile(Path("jeff.yaml"), kJeff);
  ASSERT_EQ(RunStudyrun("run jeff.yaml --shard 1/2 --quiet", dir_).exit_code, 0);
  WriteFile(Path("jeff.yaml"), "description: edited\n" + kJeff);
  ASSERT_EQ(RunStudyrun("run jeff.yaml --shard 1/2 --quiet", dir_).exit_code, 0);
  const auto r = RunStudyrun("merge out.db jeff-shard-1-of-2.db", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("holds the runs of 2 study texts"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run the shards of the current study file into new databases"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(Path("out.db")));
}

}  // namespace
}  // namespace studyrun
