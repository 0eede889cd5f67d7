// Issue 8, as an unlucky user meets it: two runs into one database, files
// that are not ours, in-memory and URI names, read-only media, queries that
// would write or hold two statements, values that cannot be stored, signals,
// and command-line values out of range. Each test failed before its fix.
#include <sys/stat.h>

#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/model/parameters.h"
#include "engine/store/schema.h"
#include "engine/store/sqlite.h"
#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::RunShell;
using testing::RunStudyrun;
using testing::TempDir;
using testing::WriteFile;
namespace fs = std::filesystem;

int64_t Count(const std::string& path, const std::string& sql) { return testing::QueryCount(path, sql); }

std::string AnalyticStudy(const std::string& name, const std::string& grid) {
  return "study: " + name + "\n" + testing::SimpleShaftModelYaml() +
         "analyses:\n  analytic:\n    max_frequency_hz: 50\nsweep:\n  grid:\n" + grid;
}

const std::string kFourCases = "    model.rotor.contact_location: [6.02, 3.01]\n    model.rotor.modes: [1, 7]\n";

class Hardening : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = TempDir("hardening"); }
  void TearDown() override {
    RunShell("chattr -R -i . 2>/dev/null; true", dir_);
    fs::remove_all(dir_);
  }
  std::string dir_;
};

TEST_F(Hardening, TwoRunsStartedTogetherNeverDuplicateACase) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("twice", kFourCases));
  int refused = 0;
  for (int attempt = 0; attempt < 12; ++attempt) {
    const std::string db = fmt::format("t{}.db", attempt);
    const auto r = RunShell(fmt::format("\"$STUDYRUN\" run s.yaml --db {0} --quiet > a.out 2>&1 & a=$!; "
                                        "sleep 0.0{1}; \"$STUDYRUN\" run s.yaml --db {0} --quiet > b.out 2>&1; b=$?; "
                                        "wait $a; echo \"exit $? $b\"; cat a.out b.out",
                                        db, attempt % 3),
                            dir_);
    EXPECT_TRUE(r.output.find("exit 0 0") != std::string::npos || r.output.find("exit 0 3") != std::string::npos ||
                r.output.find("exit 3 0") != std::string::npos)
        << r.output;
    if (r.output.find("exit 0 3") != std::string::npos || r.output.find("exit 3 0") != std::string::npos) {
      ++refused;
      EXPECT_NE(r.output.find("another studyrun run is writing this database"), std::string::npos) << r.output;
    }
    const std::string path = dir_ + "/" + db;
    EXPECT_EQ(Count(path, "SELECT count(*) FROM study_cases"), 4) << r.output;
    EXPECT_EQ(Count(path, "SELECT count(DISTINCT hash) FROM study_cases"), 4);
    EXPECT_EQ(Count(path, "SELECT count(*) FROM cases WHERE status = 'done'"), 4);
    EXPECT_EQ(Count(path, "SELECT count(*) FROM whip"), 4);
  }
  RecordProperty("refused", refused);
}

TEST_F(Hardening, AReorderedAndGrownPlanFindsEveryStoredCaseByItsHash) {
  // Plan indices shift (values reordered, one inserted, a second study in
  // between): every stored case must still be found, none stored twice.
  WriteFile(dir_ + "/a.yaml", AnalyticStudy("order", "    model.contact.friction: [0.2, 0.25, 0.3]\n"));
  WriteFile(dir_ + "/other.yaml", AnalyticStudy("other", "    model.contact.friction: [0.2, 0.25]\n"));
  WriteFile(dir_ + "/b.yaml", AnalyticStudy("order", "    model.contact.friction: [0.3, 0.22, 0.2, 0.25]\n"));
  ASSERT_EQ(RunStudyrun("run a.yaml --db o.db --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("run other.yaml --db o.db --quiet --add-study", dir_).exit_code, 0);
  const auto r = RunStudyrun("run b.yaml --db o.db", dir_);
  EXPECT_NE(r.output.find("4 cases planned, 3 already done, 1 run"), std::string::npos) << r.output;
  EXPECT_EQ(Count(dir_ + "/o.db", "SELECT count(*) FROM study_cases WHERE study = 'order'"), 4);
  EXPECT_EQ(Count(dir_ + "/o.db", "SELECT count(*) FROM study_cases"), 6);
  EXPECT_EQ(Count(dir_ + "/o.db", "SELECT count(*) FROM cases WHERE status = 'done'"), 6);
  const auto again = RunStudyrun("run a.yaml --db o.db", dir_);
  EXPECT_NE(again.output.find("3 cases planned, 3 already done, 0 run"), std::string::npos) << again.output;
}

TEST_F(Hardening, ADatabaseWithDuplicatedCasesIsRepairedByTheMigration) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("dup", kFourCases));
  ASSERT_EQ(RunStudyrun("run s.yaml --db d.db --quiet", dir_).exit_code, 0);
  {  // What the old race left: a version-1 file with every case twice.
    store::Database db(dir_ + "/d.db", store::Database::Mode::kReadWriteCreate);
    // Back to the first release's tables: without the later parameters'
    // columns and the later tables (step 1's view recreated over them).
    std::vector<std::string> views;
    {
      store::Statement v(db, "SELECT name FROM sqlite_master WHERE type = 'view'");
      while (v.Step()) views.push_back(v.Text(0));
    }
    for (const auto& view : views) db.Exec("DROP VIEW " + view);
    db.Exec("DROP TABLE record_axes; DROP TABLE rotor_mode_sets; DROP TABLE whirl_mode_rows; DROP TABLE plan_ranges;"
            "DROP TABLE setting_axes; DROP TABLE case_settings;");
    // Step 7's columns and table (the answers of issue 23).
    for (const char* column : {"whip_search", "whip_search_reason", "suggested_max_frequency_hz",
                               "any_band_friction_threshold", "any_band_friction_threshold_hz", "whip_mode_k",
                               "whip_mode_hz", "whip_mode_pinned_hz", "whip_mode_share", "coincidence",
                               "coincidence_reason"})
      db.Exec(std::string("ALTER TABLE case_results DROP COLUMN ") + column);
    db.Exec("ALTER TABLE case_results DROP COLUMN anisotropy_coupling;");  // step 8 (anisotropic supports)
    db.Exec("ALTER TABLE transient_runs DROP COLUMN observed_regime; ALTER TABLE transient_runs DROP COLUMN expected_regime;"
            "DROP TABLE whip_speed_points; ALTER TABLE sensitivity DROP COLUMN dropped_rows;");
    const auto& specs = model::ModelParameters();
    for (size_t p = model::kFirstReleaseParameters; p < specs.size(); ++p)
      db.Exec("ALTER TABLE study_cases DROP COLUMN " + model::ColumnName(specs[p]));
    db.Exec(store::ResultsSchemaSql());
    db.Exec("DROP INDEX study_cases_by_hash; ALTER TABLE runs DROP COLUMN interrupted; ALTER TABLE runs DROP COLUMN shard_index;"
            "ALTER TABLE runs DROP COLUMN shard_count; PRAGMA user_version = 1;"
            "PRAGMA application_id = 0;"
            "INSERT INTO study_cases SELECT case_id + 4, study, hash, plan_index, planned_by, rotor_type, rotor_mass,"
            " rotor_stiffness, rotor_damping, rotor_length, rotor_diameter, rotor_inner_diameter, rotor_density,"
            " rotor_youngs_modulus, rotor_modes, rotor_damping_ratio, rotor_contact_location, rotor_radius,"
            " rotor_imbalance, rotor_imbalance_location, rotor_polar_inertia, rotor_drive_torque, stator_mass,"
            " stator_stiffness, stator_damping, contact_clearance, contact_friction, contact_law, contact_stiffness,"
            " contact_damping, contact_exponent, contact_friction_direction, contact_slip_velocity FROM study_cases;"
            "INSERT INTO case_results SELECT case_id + 4, status, error, run_id, elapsed_s, max_frequency_hz, band_count,"
            " whip_hz, onset_rpm, sign_change_hz, friction_threshold, friction_threshold_hz FROM case_results;");
  }
  ASSERT_EQ(Count(dir_ + "/d.db", "SELECT count(*) FROM cases"), 8);
  const auto r = RunStudyrun("run s.yaml --db d.db", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 already done"), std::string::npos) << r.output;
  EXPECT_EQ(Count(dir_ + "/d.db", "SELECT count(*) FROM cases"), 4);
  EXPECT_EQ(Count(dir_ + "/d.db", "SELECT count(*) FROM whip"), 4);
}

TEST_F(Hardening, ASqliteFileThatIsNotOursIsRefusedAndLeftUntouched) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("foreign", kFourCases));
  {
    store::Database db(dir_ + "/theirs.db", store::Database::Mode::kReadWriteCreate);
    db.Exec("CREATE TABLE cases (id INTEGER, note TEXT); INSERT INTO cases VALUES (1, 'mine')");
  }
  const auto before = fs::file_size(dir_ + "/theirs.db");
  for (const char* command : {"run s.yaml --db theirs.db", "status theirs.db", "query theirs.db \"SELECT 1\""}) {
    const auto r = RunStudyrun(command, dir_);
    EXPECT_EQ(r.exit_code, 3) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("theirs.db: not a studyrun database (it holds the table cases)"), std::string::npos)
        << r.output;
  }
  EXPECT_EQ(fs::file_size(dir_ + "/theirs.db"), before);
  EXPECT_EQ(Count(dir_ + "/theirs.db", "SELECT count(*) FROM cases"), 1);
  EXPECT_FALSE(fs::exists(dir_ + "/theirs.db-wal"));
  // A file that is not SQLite at all.
  WriteFile(dir_ + "/text.db", "hello, this is not a database at all, just a long enough line of text..........\n");
  const auto r = RunStudyrun("status text.db", dir_);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("text.db"), std::string::npos) << r.output;
}

TEST_F(Hardening, InMemoryAndUriNamesAreRefusedOrTakenAsPlainPaths) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("names", kFourCases));
  const auto memory = RunStudyrun("run s.yaml --db :memory:", dir_);
  EXPECT_EQ(memory.exit_code, 3) << memory.output;
  EXPECT_NE(memory.output.find(":memory: is an in-memory database"), std::string::npos) << memory.output;
  const auto uri = RunStudyrun("run s.yaml --db 'file:u.db?mode=memory' --quiet", dir_);
  EXPECT_EQ(uri.exit_code, 0) << uri.output;
  ASSERT_TRUE(fs::exists(dir_ + "/file:u.db?mode=memory"));
  EXPECT_EQ(Count(dir_ + "/file:u.db?mode=memory", "SELECT count(*) FROM cases WHERE status = 'done'"), 4);
}

TEST_F(Hardening, AnOverlongDatabasePathGetsAClearMessage) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("long", kFourCases));
  const std::string name(600, 'x');
  const auto r = RunStudyrun("run s.yaml --db " + name, dir_);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("SQLite accepts database paths of fewer than 512"), std::string::npos) << r.output;
}

TEST_F(Hardening, StatusAndQueryLeaveNothingBehindAndWorkOnReadOnlyMedia) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("ro", kFourCases));
  fs::create_directories(dir_ + "/media");
  ASSERT_EQ(RunStudyrun("run s.yaml --db media/r.db --quiet", dir_).exit_code, 0);
  ASSERT_FALSE(fs::exists(dir_ + "/media/r.db-wal"));
  EXPECT_EQ(RunStudyrun("status media/r.db", dir_).exit_code, 0);
  EXPECT_EQ(RunStudyrun("query media/r.db \"SELECT count(*) FROM whip\"", dir_).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir_ + "/media/r.db-wal"));
  EXPECT_FALSE(fs::exists(dir_ + "/media/r.db-shm"));
  // Read-only media: an immutable folder, which not even root may write.
  if (RunShell("chattr +i media/r.db media", dir_).exit_code != 0) GTEST_SKIP() << "chattr +i is not available here";
  const auto status = RunStudyrun("status media/r.db", dir_);
  EXPECT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("done 4"), std::string::npos) << status.output;
  const auto query = RunStudyrun("query media/r.db \"SELECT count(*) AS n FROM whip\" --csv", dir_);
  EXPECT_EQ(query.exit_code, 0) << query.output;
  EXPECT_EQ(query.output, "n\n4\n");
  const auto run = RunStudyrun("run s.yaml --db media/r.db", dir_);
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_NE(run.output.find("media/r.db"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir_ + "/media/r.db-wal"));
}

TEST_F(Hardening, QueryRefusesWritesBeforeTheyHappenAndASecondStatement) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("q", kFourCases));
  ASSERT_EQ(RunStudyrun("run s.yaml --db q.db --quiet", dir_).exit_code, 0);
  const auto vacuum = RunStudyrun("query q.db \"VACUUM INTO 'x.db'\"", dir_);
  EXPECT_EQ(vacuum.exit_code, 2) << vacuum.output;
  EXPECT_FALSE(fs::exists(dir_ + "/x.db"));
  const auto two = RunStudyrun("query q.db \"SELECT 1; DROP TABLE runs\"", dir_);
  EXPECT_EQ(two.exit_code, 2);
  EXPECT_NE(two.output.find("more than one SQL statement"), std::string::npos) << two.output;
  EXPECT_EQ(two.output.find("\n1\n"), std::string::npos) << "the first statement must not run: " << two.output;
  EXPECT_EQ(Count(dir_ + "/q.db", "SELECT count(*) FROM runs"), 1);
  // One statement with a trailing semicolon and a comment is fine.
  const auto one = RunStudyrun("query q.db \"SELECT count(*) AS n FROM whip; -- the whips\" --csv", dir_);
  EXPECT_EQ(one.exit_code, 0) << one.output;
  EXPECT_EQ(one.output, "n\n4\n");
}

TEST_F(Hardening, QueryStreamsItsRows) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("stream", kFourCases));
  ASSERT_EQ(RunStudyrun("run s.yaml --db s.db --quiet", dir_).exit_code, 0);
  const auto r = RunStudyrun(
      "query s.db \"WITH RECURSIVE n(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM n WHERE i < 3000) SELECT i FROM n\"",
      dir_);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("\n3000\n"), std::string::npos);
  EXPECT_EQ(r.output.rfind("i\n----\n1\n", 0), 0u) << r.output.substr(0, 40);
}

TEST_F(Hardening, AValueThatCannotBeStoredFailsItsCaseOnlyAndNamesIt) {
  // An undamped stator tuned exactly onto a friction-curve sample (5 Hz of
  // 50 Hz / 10 points): Re S is 0/0 there.
  const double w = 2 * M_PI * 5.0;
  std::string model = testing::SimpleShaftModelYaml();
  const std::string stator = "    mass: 139\n    stiffness: 3.361e6\n    damping: 216\n";
  model.replace(model.find(stator), stator.size(),
                fmt::format("    mass: 1\n    stiffness: {:.17g}\n    damping: 0\n", w * w));
  WriteFile(dir_ + "/s.yaml", "study: nan\n" + model +
                                  "analyses:\n  analytic:\n    max_frequency_hz: 50\n    curve_points: 10\n"
                                  "sweep:\n  grid:\n    model.stator.mass: [1, 2, 3]\n");
  const auto r = RunStudyrun("run s.yaml --db n.db", dir_);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("3 run (1 failed)"), std::string::npos) << r.output;
  EXPECT_EQ(Count(dir_ + "/n.db", "SELECT count(*) FROM cases WHERE status = 'done'"), 2);
  EXPECT_EQ(Count(dir_ + "/n.db",
                  "SELECT count(*) FROM cases WHERE case_id = 1 AND status = 'failed' AND error LIKE "
                  "'case 1: its results could not be stored: NOT NULL constraint failed: "
                  "friction_curve_points.re_s_m_per_n%'"),
            1);
  EXPECT_EQ(Count(dir_ + "/n.db", "SELECT count(*) FROM friction_curve WHERE case_id = 1"), 0);
  EXPECT_EQ(Count(dir_ + "/n.db", "SELECT count(*) FROM friction_curve"), 20);
  // A rerun by the same build keeps the failure (it is final: the same code
  // fails the same way) and still exits 1; --retry-failed runs it again.
  const auto again = RunStudyrun("run s.yaml --db n.db", dir_);
  EXPECT_EQ(again.exit_code, 1) << again.output;
  EXPECT_NE(again.output.find("2 already done, 1 failed before (final), 0 run (0 failed)"), std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("--retry-failed runs them"), std::string::npos) << again.output;
  const auto retried = RunStudyrun("run s.yaml --db n.db --retry-failed", dir_);
  EXPECT_NE(retried.output.find("2 already done, 1 run (1 failed)"), std::string::npos) << retried.output;
}

TEST_F(Hardening, JobsOutOfRangeAndUnknownCommandsGetClearMessages) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("jobs", kFourCases));
  for (const char* jobs : {"100000", "40000", "abc", "-1", "2x"}) {
    const auto r = RunStudyrun(std::string("run s.yaml --jobs ") + jobs, dir_);
    EXPECT_EQ(r.exit_code, 2) << jobs << ": " << r.output;
    EXPECT_NE(r.output.find("--jobs"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("1.79769e+308"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ + "/jobs.db"));
  const auto unknown = RunStudyrun("rnu s.yaml", dir_);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("unknown command 'rnu' (did you mean 'run'?)"), std::string::npos) << unknown.output;
}

// 400 short transient cases: several seconds on one job.
std::string SlowStudy(const std::string& name) {
  return "study: " + name + "\n" + testing::SimpleShaftModelYaml() +
         "analyses:\n  transient:\n    speeds_rpm: [180]\n    duration_s: 2\n"
         "    initial: {eccentricity: 1.0005, precession_hz: -5}\n"
         "sweep:\n  grid:\n    model.contact.friction: {linspace: [0.1, 0.3, 400]}\n";
}

// Each case is one transient run: the case in flight at the Ctrl-C is discarded
// whole (no transient row, still pending) and rerun on resume.
TEST_F(Hardening, SigintKeepsFinishedCasesDiscardsTheTransientInFlightWholeAndTheRunResumes) {
  WriteFile(dir_ + "/t.yaml", SlowStudy("sig"));
  const auto r = RunShell("\"$STUDYRUN\" run t.yaml --db s.db --jobs 1 & p=$!; sleep 1.5; kill -INT $p; wait $p; "
                          "echo \"exit $?\"",
                          dir_);
  ASSERT_NE(r.output.find("exit 130"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("interrupted: run again to resume"), std::string::npos) << r.output;
  const std::string db = dir_ + "/s.db";
  const int64_t done = Count(db, "SELECT count(*) FROM cases WHERE status = 'done'");
  EXPECT_GT(done, 0);
  EXPECT_LT(done, 400);
  EXPECT_EQ(Count(db, "SELECT interrupted FROM runs"), 1);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM runs WHERE finished_at IS NOT NULL"), 1);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM transient"), done) << "a transient row for each done case, none for the rest";
  EXPECT_EQ(Count(db, "SELECT count(*) FROM transient t JOIN cases c USING (case_id) WHERE c.status <> 'done'"), 0);
  const auto resumed = RunStudyrun("run t.yaml --db s.db --jobs 2", dir_);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(std::to_string(done) + " already done"), std::string::npos) << resumed.output;
  EXPECT_EQ(Count(db, "SELECT count(*) FROM cases WHERE status = 'done'"), 400);
}

TEST_F(Hardening, SigtermExitsWith143) {
  WriteFile(dir_ + "/t.yaml", SlowStudy("term"));
  const auto r = RunShell("\"$STUDYRUN\" run t.yaml --db s.db --jobs 1 --quiet & p=$!; sleep 1; kill -TERM $p; wait $p; "
                          "echo \"exit $?\"",
                          dir_);
  EXPECT_NE(r.output.find("exit 143"), std::string::npos) << r.output;
  EXPECT_EQ(Count(dir_ + "/s.db", "SELECT interrupted FROM runs"), 1);
}

TEST_F(Hardening, AFullDiskExitsThreeNamingTheFileAndLeavesItSound) {
  fs::create_directories(dir_ + "/tiny");
  if (RunShell("mount -t tmpfs -o size=600k tmpfs tiny", dir_).exit_code != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("full", "    model.rotor.contact_location: {linspace: [0.5, 11.5, 100]}\n"
                                                    "    model.rotor.damping_ratio: {logspace: [0.001, 0.05, 100]}\n"));
  const auto r = RunStudyrun("run s.yaml --db tiny/f.db", dir_);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("tiny/f.db: SQL error: database or disk is full"), std::string::npos) << r.output;
  EXPECT_EQ(Count(dir_ + "/tiny/f.db", "SELECT count(*) FROM pragma_integrity_check WHERE integrity_check = 'ok'"), 1);
  RunShell("umount tiny", dir_);
}

// A file size limit (ulimit -f, as a batch system sets one) is a full disk
// too: SIGXFSZ would kill studyrun without a word, leaving a merge's
// OUT.merging and an empty OUT; it is an error naming the file, exit 3.
TEST_F(Hardening, AFileSizeLimitIsAFullDiskNotAKill) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("limit", "    model.rotor.contact_location: {linspace: [0.5, 11.5, 100]}\n"
                                                     "    model.rotor.damping_ratio: {logspace: [0.001, 0.05, 30]}\n"));
  const auto run = RunShell("ulimit -f 200; \"$STUDYRUN\" run s.yaml --db f.db --quiet; echo \"exit $?\"", dir_);
  EXPECT_NE(run.output.find("exit 3"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("error: f.db: SQL error: "), std::string::npos) << run.output;
  EXPECT_EQ(Count(dir_ + "/f.db", "SELECT count(*) FROM pragma_integrity_check WHERE integrity_check = 'ok'"), 1);

  ASSERT_EQ(RunStudyrun("run s.yaml --db whole.db --quiet", dir_).exit_code, 0);
  const auto merge = RunShell("ulimit -f 200; \"$STUDYRUN\" merge out.db whole.db; echo \"exit $?\"", dir_);
  EXPECT_NE(merge.output.find("exit 3"), std::string::npos) << merge.output;
  EXPECT_NE(merge.output.find("error: "), std::string::npos) << merge.output;
  EXPECT_FALSE(fs::exists(dir_ + "/out.db")) << merge.output;
  EXPECT_FALSE(fs::exists(dir_ + "/out.db.merging")) << merge.output;
}

TEST_F(Hardening, PlanWarnsAboutATransientThatNeedsFarMoreStepsThanUsual) {
  WriteFile(dir_ + "/t.yaml", "study: long\n" + testing::SimpleShaftModelYaml() +
                                  "analyses:\n  transient:\n    speeds_rpm: [120]\n    duration_s: 1e6\n");
  const auto r = RunStudyrun("plan t.yaml", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: analyses.transient: the longest run (120 rpm) needs at least 2.4e+09 integrator steps"),
            std::string::npos)
      << r.output;
  WriteFile(dir_ + "/u.yaml", "study: usual\n" + testing::SimpleShaftModelYaml() +
                                  "analyses:\n  transient:\n    speeds_rpm: [120]\n    duration_s: 10\n");
  EXPECT_EQ(RunStudyrun("plan u.yaml", dir_).output.find("integrator steps"), std::string::npos);
}

TEST_F(Hardening, AFailedTransientRunStoresNullForWhatItDidNotCompute) {
  std::string model = testing::SimpleShaftModelYaml();
  model += "    friction_direction: fixed\n";  // Black's constant-direction friction diverges
  WriteFile(dir_ + "/t.yaml", "study: tnull\n" + model +
                                  "analyses:\n  transient:\n    speeds_rpm: [180, 360]\n    duration_s: 2\n"
                                  "    initial: {eccentricity: 1.0005, precession_hz: -5}\n");
  const auto r = RunStudyrun("run t.yaml --db t.db", dir_);
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const std::string db = dir_ + "/t.db";
  EXPECT_EQ(Count(db, "SELECT count(*) FROM transient WHERE status = 'failed'"), 2);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM transient WHERE status = 'failed' AND precession_hz IS NULL AND "
                      "slip_ratio IS NULL AND contact_fraction IS NULL AND mean_eccentricity IS NULL AND "
                      "peak_normal_force_n IS NULL AND dominant_hz IS NULL AND end_speed_rpm IS NULL AND "
                      "steps > 0 AND regime = 'failed'"),
            2);
}

}  // namespace
}  // namespace studyrun
