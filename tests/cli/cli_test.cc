// End-to-end tests of the studyrun binary: run, resume after kill -9,
// thread-count independence, read-only query, plan and status.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "engine/store/schema.h"
#include "engine/store/sqlite.h"
#include "tests/test_support.h"

extern char** environ;

namespace studyrun {
namespace {

using testing::RunStudyrun;
using testing::TempDir;
using testing::WriteFile;
namespace fs = std::filesystem;

// Every stored result, compared exactly (doubles as stored), keyed by hash.
const char* kResultTables[] = {
    "SELECT c.hash, o.status, o.error FROM {db}.study_cases c JOIN {db}.case_results o USING (case_id)",
    "SELECT c.hash, a.band_count, a.whip_hz, a.onset_rpm, a.sign_change_hz, a.friction_threshold FROM {db}.case_results a "
    "JOIN {db}.study_cases c USING (case_id)",
    "SELECT c.hash, b.k, b.low_hz, b.high_hz, b.low_rpm, b.high_rpm FROM {db}.whirl_bands b JOIN {db}.study_cases c USING (case_id)",
};

std::string Replace(std::string s, const std::string& db) {
  for (size_t p; (p = s.find("{db}")) != std::string::npos;) s.replace(p, 4, db);
  return s;
}

// Number of rows that differ between two databases, over all result tables.
int64_t Differences(const std::string& a, const std::string& b) {
  store::Database db(a, store::Database::Mode::kReadWriteCreate);
  db.Exec("ATTACH '" + b + "' AS other");
  int64_t n = 0;
  for (const char* q : kResultTables) {
    n += db.QueryInt("SELECT count(*) FROM (" + Replace(q, "main") + " EXCEPT " + Replace(q, "other") + ")");
    n += db.QueryInt("SELECT count(*) FROM (" + Replace(q, "other") + " EXCEPT " + Replace(q, "main") + ")");
  }
  return n;
}

int64_t Count(const std::string& path, const std::string& sql) { return testing::QueryCount(path, sql); }

std::string AnalyticStudy(const std::string& name, const std::string& grid) {
  return "study: " + name + "\n" + testing::SimpleShaftModelYaml() + "analyses:\n  analytic:\n    max_frequency_hz: 50\nsweep:\n  grid:\n" +
         grid;
}

const std::string kLargeGrid =
    "    model.rotor.contact_location: {linspace: [0.5, 11.5, 200]}\n"
    "    model.rotor.modes: {range: [1, 7, 1]}\n"
    "    model.rotor.damping_ratio: {logspace: [0.001, 0.05, 30]}\n";  // 42,000 cases

class Cli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = TempDir("cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(Cli, RunWritesTheStudyDatabaseAndExitsZero) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("small", "    model.rotor.contact_location: [6.02, 3.01]\n    model.rotor.modes: [1, 7]\n"));
  const auto r = RunStudyrun("run s.yaml", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(dir_ + "/small.db"));
  EXPECT_EQ(Count(dir_ + "/small.db", "SELECT count(*) FROM cases WHERE status = 'done'"), 4);
  EXPECT_EQ(Count(dir_ + "/small.db", "SELECT count(*) FROM whip"), 4);
  EXPECT_EQ(Count(dir_ + "/small.db", "SELECT count(*) FROM runs WHERE finished_at IS NOT NULL AND study_text LIKE 'study: small%'"), 1);
}

TEST_F(Cli, ACaseBelowTheFrictionThresholdHasNoBandAndNoWhipInSql) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("nob", "    model.contact.friction: [0.005, 0.25]\n"));
  ASSERT_EQ(RunStudyrun("run s.yaml", dir_).exit_code, 0);
  const std::string db = dir_ + "/nob.db";
  EXPECT_EQ(Count(db, "SELECT count(*) FROM whirl_ranges JOIN cases USING (case_id) WHERE contact_friction = 0.005"
                      " AND low_hz < 20"), 0);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM whip JOIN cases USING (case_id) WHERE contact_friction = 0.005"), 0);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM analytic JOIN cases USING (case_id) WHERE contact_friction = 0.005"
                      " AND whip_hz IS NULL AND friction_threshold > 0.005"), 1);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM whip JOIN cases USING (case_id) WHERE contact_friction = 0.25"), 1);
}

TEST_F(Cli, PlanValidatesAndWritesNothing) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("p", kLargeGrid));
  const auto r = RunStudyrun("plan s.yaml", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("42000 cases"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rotor_contact_location"), std::string::npos) << r.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(Cli, RerunSkipsDoneCasesAndAChangedStudyAddsOnlyItsNewCases) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("grow", "    model.rotor.modes: [1, 7]\n"));
  ASSERT_EQ(RunStudyrun("run s.yaml", dir_).exit_code, 0);
  const auto again = RunStudyrun("run s.yaml", dir_);
  EXPECT_NE(again.output.find("2 already done, 0 run"), std::string::npos) << again.output;
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("grow", "    model.rotor.modes: [1, 3, 7]\n"));
  const auto grown = RunStudyrun("run s.yaml", dir_);
  EXPECT_NE(grown.output.find("2 already done, 1 run"), std::string::npos) << grown.output;
  EXPECT_EQ(Count(dir_ + "/grow.db", "SELECT count(*) FROM cases"), 3);
  EXPECT_EQ(Count(dir_ + "/grow.db", "SELECT count(*) FROM runs"), 3);
}

TEST_F(Cli, ResultsDoNotDependOnTheNumberOfJobs) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("jobs", kLargeGrid));
  ASSERT_EQ(RunStudyrun("run s.yaml --db one.db --jobs 1 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("run s.yaml --db two.db --jobs 2 --quiet", dir_).exit_code, 0);
  EXPECT_EQ(Count(dir_ + "/one.db", "SELECT count(*) FROM cases WHERE status = 'done'"), 42000);
  EXPECT_EQ(Differences(dir_ + "/one.db", dir_ + "/two.db"), 0);
}

TEST_F(Cli, KilledRunLosesNothingAndResumesToIdenticalResults) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("kill", kLargeGrid));
  ASSERT_EQ(RunStudyrun("run s.yaml --db whole.db --quiet", dir_).exit_code, 0);

  // Start a run, kill -9 it once some results are committed.
  const std::string db = dir_ + "/killed.db";
  pid_t pid;
  std::vector<std::string> args = {STUDYRUN_BINARY, "run", dir_ + "/s.yaml", "--db", db, "--jobs", "1", "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ASSERT_EQ(posix_spawn(&pid, STUDYRUN_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  int64_t done_at_kill = 0;
  for (int i = 0; i < 2000 && done_at_kill == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    try {
      // The table, not the view: the poll must be cheap next to the run it watches.
      if (fs::exists(db)) done_at_kill = Count(db, "SELECT count(*) FROM case_results WHERE status = 'done'");
    } catch (const std::exception&) {  // schema not there yet
    }
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  ASSERT_GT(done_at_kill, 0);

  EXPECT_EQ(Count(db, "SELECT count(*) FROM pragma_integrity_check WHERE integrity_check = 'ok'"), 1);
  const int64_t done_after_kill = Count(db, "SELECT count(*) FROM cases WHERE status = 'done'");
  EXPECT_GE(done_after_kill, done_at_kill);
  EXPECT_LT(done_after_kill, 42000);
  const auto status_output = RunStudyrun("status '" + db + "'", dir_);
  EXPECT_NE(status_output.output.find("pending"), std::string::npos);

  const auto resumed = RunStudyrun("run s.yaml --db killed.db", dir_);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(std::to_string(done_after_kill) + " already done"), std::string::npos) << resumed.output;
  EXPECT_EQ(Count(db, "SELECT count(*) FROM cases WHERE status = 'done'"), 42000);
  EXPECT_EQ(Differences(dir_ + "/whole.db", db), 0);
}

std::string TransientStudy(const std::string& name, const std::string& extra_contact = "") {
  std::string model = testing::SimpleShaftModelYaml();
  model.replace(model.find("    friction: 0.25\n"), 19, "    friction: 0.25\n    stiffness: 1.0e9\n" + extra_contact);
  return "study: " + name + "\n" + model +
         "analyses:\n  analytic:\n    max_frequency_hz: 50\n  transient:\n    speeds_rpm: [50, 180, 360]\n"
         "    duration_s: 2\n    initial: {eccentricity: 1.0005, precession_hz: -5}\n"
         "sweep:\n  grid:\n    model.rotor.contact_location: [6.02, 3.01]\n    model.rotor.modes: [1, 3]\n";
}

TEST_F(Cli, TransientResultsDoNotDependOnTheNumberOfJobs) {
  WriteFile(dir_ + "/t.yaml", TransientStudy("tjobs"));
  ASSERT_EQ(RunStudyrun("run t.yaml --db one.db --jobs 1 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("run t.yaml --db two.db --jobs 2 --quiet", dir_).exit_code, 0);
  store::Database db(dir_ + "/one.db", store::Database::Mode::kReadWriteCreate);
  db.Exec("ATTACH '" + dir_ + "/two.db' AS other");
  const std::string columns =
      "c.hash, t.speed_rpm, t.status, t.precession_hz, t.regime, t.slip_ratio, t.contact_fraction, t.mean_eccentricity,"
      " t.peak_normal_force_n, t.spectrum_backward_hz, t.steps";
  const std::string a = "SELECT " + columns + " FROM main.transient_runs t JOIN main.study_cases c USING (case_id)";
  const std::string b = "SELECT " + columns + " FROM other.transient_runs t JOIN other.study_cases c USING (case_id)";
  EXPECT_EQ(db.QueryInt("SELECT count(*) FROM (" + a + ")"), 12);
  EXPECT_EQ(db.QueryInt("SELECT count(*) FROM (" + a + " EXCEPT " + b + ")"), 0);
  EXPECT_EQ(db.QueryInt("SELECT count(*) FROM (" + b + " EXCEPT " + a + ")"), 0);
}

TEST_F(Cli, AFailingRunIsRecordedWithItsReasonAndTheStudyGoesOn) {
  // Black's constant-direction friction pumps the motion without bound.
  WriteFile(dir_ + "/t.yaml", TransientStudy("tfail", "    friction_direction: fixed\n"));
  const auto r = RunStudyrun("run t.yaml", dir_);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("4 run (4 failed)"), std::string::npos) << r.output;
  const std::string db = dir_ + "/tfail.db";
  EXPECT_EQ(Count(db, "SELECT count(*) FROM cases WHERE status = 'failed' AND error LIKE '%diverged%'"), 4);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM transient WHERE regime = 'failed' AND error LIKE '%diverged%'"), 12);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM analytic"), 4);  // the analytic part of each case is kept
  const auto status = RunStudyrun("status tfail.db", dir_);
  EXPECT_NE(status.output.find("failed 4"), std::string::npos) << status.output;
}

TEST_F(Cli, QueryIsReadOnlyAndPrintsTablesOrCsv) {
  WriteFile(dir_ + "/s.yaml", AnalyticStudy("q", "    model.rotor.modes: [1, 7]\n"));
  ASSERT_EQ(RunStudyrun("run s.yaml", dir_).exit_code, 0);
  const auto table = RunStudyrun("query q.db \"SELECT case_id, round(whip_hz, 3) AS whip FROM whip ORDER BY case_id\"", dir_);
  EXPECT_EQ(table.exit_code, 0);
  EXPECT_NE(table.output.find("case_id  whip"), std::string::npos) << table.output;
  EXPECT_NE(table.output.find("8.299"), std::string::npos) << table.output;
  const auto csv = RunStudyrun("query q.db \"SELECT case_id, k FROM whirl_ranges ORDER BY case_id, k\" --csv", dir_);
  EXPECT_EQ(csv.output.rfind("case_id,k\n1,1\n", 0), 0u) << csv.output;
  // CSV numbers read back to the stored doubles exactly.
  const auto exact = RunStudyrun("query q.db \"SELECT whip_hz FROM whip WHERE case_id = 1\" --csv", dir_);
  store::Database qdb(dir_ + "/q.db", store::Database::Mode::kReadOnly);
  store::Statement stored(qdb, "SELECT whip_hz FROM whip WHERE case_id = 1");
  ASSERT_TRUE(stored.Step());
  EXPECT_EQ(std::stod(exact.output.substr(exact.output.find('\n') + 1)), stored.Double(0)) << exact.output;
  for (const char* write : {"DELETE FROM case_results", "DROP VIEW whip", "INSERT INTO runs (study) VALUES ('x')",
                            "CREATE TABLE t (x)", "PRAGMA user_version = 7"}) {
    const auto r = RunStudyrun(std::string("query q.db \"") + write + "\"", dir_);
    EXPECT_NE(r.exit_code, 0) << write;
  }
  EXPECT_EQ(Count(dir_ + "/q.db", "SELECT count(*) FROM cases"), 2);
  EXPECT_EQ(Count(dir_ + "/q.db", "PRAGMA user_version"), store::kSchemaVersion);
}

TEST_F(Cli, VersionAndHelpTeach) {
  const auto v = RunStudyrun("--version", dir_);
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.output.find("studyrun 0."), std::string::npos) << v.output;
  const auto h = RunStudyrun("--help", dir_);
  EXPECT_EQ(h.exit_code, 0);
  for (const char* word : {"run", "plan", "status", "query", "Examples", "whirl_ranges"})
    EXPECT_NE(h.output.find(word), std::string::npos) << word;
  EXPECT_EQ(RunStudyrun("frobnicate", dir_).exit_code, 2);
}

}  // namespace
}  // namespace studyrun
