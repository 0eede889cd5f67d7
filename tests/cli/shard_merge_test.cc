// Shards and merge without a scheduler: shards run by hand in any order (one
// killed with kill -9 and resumed), merged in any order and merged twice,
// give the single-machine views bit for bit; merge refuses what is not a
// shard of the same study text.
#include <filesystem>

#include <gtest/gtest.h>

#include "engine/store/sqlite.h"
#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::RunShell;
using testing::RunStudyrun;
using testing::WriteFile;
namespace fs = std::filesystem;

class ShardMerge : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::TempDir("shards"); }
  void TearDown() override { fs::remove_all(dir_); }
  // Every view of a database, exactly (scripts/dump-views).
  std::string Views(const std::string& db) {
    const auto r = RunShell("'" STUDYRUN_SOURCE_DIR "/scripts/dump-views' " + db, dir_);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  }
  std::string dir_;
};

std::string Study(const std::string& analyses, const std::string& grid) {
  return "study: sharded\n" + testing::SimpleShaftModelYaml() + analyses + "sweep:\n  grid:\n" + grid;
}

const std::string kAnalytic = "analyses:\n  analytic:\n    max_frequency_hz: 50\n    curve_points: 20\n";
const std::string kGrid =
    "    model.rotor.contact_location: {linspace: [1, 11, 500]}\n    model.rotor.modes: [1, 3, 7]\n"
    "    model.contact.friction: [0.2, 0.25, 0.3]\n";  // 4,500 cases

TEST_F(ShardMerge, ShardsInAnyOrderOneKilledMergedInAnyOrderAndTwiceGiveTheSingleRun) {
  WriteFile(dir_ + "/s.yaml", Study(kAnalytic, kGrid));
  ASSERT_EQ(RunStudyrun("run s.yaml --db whole.db --quiet", dir_).exit_code, 0);
  for (const char* k : {"3", "1", "4"}) ASSERT_EQ(RunStudyrun(std::string("run s.yaml --shard ") + k + "/4 --quiet", dir_).exit_code, 0);
  // Shard 2 is killed as soon as it has stored something, then resumed.
  const auto killed = RunShell(
      "\"$STUDYRUN\" run s.yaml --shard 2/4 --jobs 1 --quiet & p=$!; "
      "for i in $(seq 1 400); do [ -s sharded-shard-2-of-4.db ] && break; sleep 0.005; done; kill -9 $p; wait $p; echo \"exit $?\"",
      dir_);
  ASSERT_NE(killed.output.find("exit 137"), std::string::npos) << "shard 2 finished before it could be killed";
  ASSERT_EQ(RunStudyrun("run s.yaml --shard 2/4 --quiet", dir_).exit_code, 0);
  const auto status = RunStudyrun("status sharded-shard-1-of-4.db sharded-shard-2-of-4.db sharded-shard-3-of-4.db"
                                  " sharded-shard-4-of-4.db",
                                  dir_);
  EXPECT_NE(status.output.find("total                    4500"), std::string::npos) << status.output;

  const std::string whole = Views("whole.db");
  ASSERT_EQ(RunStudyrun("merge a.db sharded-shard-4-of-4.db sharded-shard-2-of-4.db", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge a.db sharded-shard-1-of-4.db sharded-shard-3-of-4.db sharded-shard-2-of-4.db", dir_).exit_code, 0);
  EXPECT_EQ(Views("a.db"), whole);
  const int64_t runs = [&] {
    store::Database db(dir_ + "/a.db", store::Database::Mode::kReadOnly);
    return db.QueryInt("SELECT count(*) FROM runs");
  }();
  ASSERT_EQ(RunStudyrun("merge a.db sharded-shard-1-of-4.db", dir_).exit_code, 0);  // again: nothing changes
  EXPECT_EQ(Views("a.db"), whole);
  store::Database db(dir_ + "/a.db", store::Database::Mode::kReadOnly);
  EXPECT_EQ(db.QueryInt("SELECT count(*) FROM runs"), runs);
  EXPECT_EQ(db.QueryInt("SELECT count(DISTINCT shard_index) FROM runs WHERE shard_count = 4"), 4);
  ASSERT_EQ(RunStudyrun("merge b.db sharded-shard-2-of-4.db sharded-shard-1-of-4.db sharded-shard-4-of-4.db"
                        " sharded-shard-3-of-4.db",
                        dir_)
                .exit_code,
            0);
  EXPECT_EQ(Views("b.db"), whole);
}

TEST_F(ShardMerge, TransientShardsMergeToTheSingleRun) {
  const std::string transient =
      "analyses:\n  analytic:\n    max_frequency_hz: 50\n  transient:\n    speeds_rpm: [180, 360]\n    duration_s: 2\n"
      "    store_series: 50\n    initial: {eccentricity: 1.0005, precession_hz: -5}\n";
  WriteFile(dir_ + "/t.yaml", Study(transient, "    model.contact.friction: [0.2, 0.25, 0.3]\n"));
  ASSERT_EQ(RunStudyrun("run t.yaml --db whole.db --quiet", dir_).exit_code, 0);
  for (const char* k : {"2", "1"}) ASSERT_EQ(RunStudyrun(std::string("run t.yaml --shard ") + k + "/2 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge m.db sharded-shard-2-of-2.db sharded-shard-1-of-2.db", dir_).exit_code, 0);
  const std::string views = Views("m.db");
  EXPECT_EQ(views, Views("whole.db"));
  EXPECT_NE(views.find("== series"), std::string::npos);
}

TEST_F(ShardMerge, AShardRunIntoTheCompleteStudySupersedesNothing) {
  // Issue 19 item 6: shard 1/3 of the same plan run into a database holding
  // the whole study hid two thirds of the done cases ("superseded 12").
  WriteFile(dir_ + "/s.yaml", Study(kAnalytic, "    model.rotor.modes: [1, 3, 5, 7, 9, 11]\n"
                                              "    model.contact.friction: [0.2, 0.25, 0.3]\n"));  // 18 cases
  ASSERT_EQ(RunStudyrun("run s.yaml --db whole.db --quiet", dir_).exit_code, 0);
  const std::string whole = Views("whole.db");
  for (const char* k : {"1", "3", "2"}) {
    const auto r = RunStudyrun(std::string("run s.yaml --db whole.db --shard ") + k + "/3", dir_);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("6 cases planned, 6 already done, 0 run"), std::string::npos) << r.output;
    const auto status = RunStudyrun("status whole.db", dir_);
    EXPECT_NE(status.output.find("done 18\n"), std::string::npos) << status.output;
    EXPECT_EQ(status.output.find("superseded"), std::string::npos) << status.output;
  }
  EXPECT_EQ(Views("whole.db"), whole);
  // The same the other way round: the shards first, the whole plan over them.
  for (const char* k : {"2", "1"}) ASSERT_EQ(RunStudyrun(std::string("run s.yaml --db parts.db --quiet --shard ") + k + "/3", dir_).exit_code, 0);
  EXPECT_EQ(testing::QueryCount(dir_ + "/parts.db", "SELECT count(*) FROM cases"), 12);
  ASSERT_EQ(RunStudyrun("run s.yaml --db parts.db --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("run s.yaml --db parts.db --quiet --shard 2/3", dir_).exit_code, 0);
  EXPECT_EQ(testing::QueryCount(dir_ + "/parts.db", "SELECT count(*) FROM cases WHERE status = 'done'"), 18);
  EXPECT_EQ(testing::QueryCount(dir_ + "/parts.db", "SELECT count(*) FROM all_cases"), 18);
}

TEST_F(ShardMerge, RefusesAShardOfAChangedStudyFileAndFilesThatAreNotOursLeavingTheOutputAsItWas) {
  WriteFile(dir_ + "/s.yaml", Study(kAnalytic, "    model.contact.friction: [0.2, 0.25, 0.3]\n"));
  ASSERT_EQ(RunStudyrun("run s.yaml --shard 1/2 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge out.db sharded-shard-1-of-2.db", dir_).exit_code, 0);
  const std::string before = Views("out.db");
  WriteFile(dir_ + "/s.yaml", Study(kAnalytic, "    model.contact.friction: [0.2, 0.25, 0.35]\n"));  // changed
  ASSERT_EQ(RunStudyrun("run s.yaml --shard 2/2 --quiet", dir_).exit_code, 0);
  const auto changed = RunStudyrun("merge out.db sharded-shard-2-of-2.db", dir_);
  EXPECT_EQ(changed.exit_code, 2);
  EXPECT_NE(changed.output.find("sharded-shard-2-of-2.db: holds study 'sharded' of another study text"), std::string::npos)
      << changed.output;
  WriteFile(dir_ + "/notes.db", "not a database, not even SQLite, just some text long enough to look like a file\n");
  const auto foreign = RunStudyrun("merge out.db notes.db", dir_);
  EXPECT_EQ(foreign.exit_code, 2);
  EXPECT_NE(foreign.output.find("notes.db"), std::string::npos) << foreign.output;
  EXPECT_EQ(Views("out.db"), before);
  EXPECT_FALSE(fs::exists(dir_ + "/out.db.merging"));
}

TEST_F(ShardMerge, AMergeIntoADatabaseARunIsWritingIsRefused) {
  WriteFile(dir_ + "/s.yaml", Study(kAnalytic, "    model.contact.friction: [0.2, 0.25]\n"));
  ASSERT_EQ(RunStudyrun("run s.yaml --shard 1/2 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge out.db sharded-shard-1-of-2.db", dir_).exit_code, 0);
  // Hold the writer's lock on out.db as a run does, and merge into it.
  const auto r = RunShell("flock -x out.db sleep 2 & sleep 0.3; \"$STUDYRUN\" merge out.db sharded-shard-1-of-2.db; "
                          "echo \"exit $?\"; wait",
                          dir_);
  EXPECT_NE(r.output.find("exit 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("out.db: another studyrun run is writing this database"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ + "/out.db.merging"));
}

TEST_F(ShardMerge, AShardSpecificationOutOfRangeIsRefused) {
  WriteFile(dir_ + "/s.yaml", Study(kAnalytic, "    model.contact.friction: [0.2, 0.25]\n"));
  for (const char* bad : {"0/4", "5/4", "2", "a/b", "-1/4", "1/0"}) {
    const auto r = RunStudyrun(std::string("run s.yaml --shard ") + bad, dir_);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.output.find("--shard takes K/N"), std::string::npos) << r.output;
  }
}

TEST_F(ShardMerge, SubmitWritesTheJobScriptsAndNamesWhatToInstallWithoutSlurm) {
  WriteFile(dir_ + "/s.yaml", Study(kAnalytic, "    model.contact.friction: [0.2, 0.25]\n"));
  const auto dry = RunStudyrun("submit s.yaml --tasks 3 --cpus-per-task 2 --time 01:00:00 --dir jobs --dry-run", dir_);
  EXPECT_EQ(dry.exit_code, 0) << dry.output;
  for (const char* part : {"#SBATCH --array=1-3", "#SBATCH --cpus-per-task=2", "#SBATCH --time=\"01:00:00\"",
                           "--shard \"$SLURM_ARRAY_TASK_ID/3\"", "sharded-shard-'*'-of-3.db", "--dependency=afterok:"})
    EXPECT_NE(dry.output.find(part), std::string::npos) << part << "\n" << dry.output;
  EXPECT_TRUE(fs::exists(dir_ + "/jobs/sharded-shards.sbatch"));
  EXPECT_TRUE(fs::exists(dir_ + "/jobs/sharded-merge.sbatch"));
  EXPECT_TRUE(fs::is_directory(dir_ + "/jobs/shards"));
  // The array script, run by hand as Slurm would run task 2, writes shard 2.
  const auto task = RunShell("SLURM_ARRAY_TASK_ID=2 SLURM_CPUS_PER_TASK=1 bash jobs/sharded-shards.sbatch", dir_);
  EXPECT_EQ(task.exit_code, 0) << task.output;
  EXPECT_TRUE(fs::exists(dir_ + "/jobs/shards/sharded-shard-2-of-3.db"));
  const auto no_slurm = RunShell("PATH=/nonexistent \"$STUDYRUN\" submit s.yaml --tasks 3 --dir jobs", dir_);
  EXPECT_EQ(no_slurm.exit_code, 3) << no_slurm.output;
  EXPECT_NE(no_slurm.output.find("sbatch not found"), std::string::npos) << no_slurm.output;
  EXPECT_NE(no_slurm.output.find("slurm-client"), std::string::npos) << no_slurm.output;
}

}  // namespace
}  // namespace studyrun
