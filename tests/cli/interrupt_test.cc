// Ctrl-C during long transient runs (issue 19, item 12): a study of one case
// with many long speeds used to run every speed to its end after SIGINT
// (180 s), exit 0 and not say it was interrupted. Now the integrator reads the
// stop flag every few steps: the run stops at once, the unfinished case is
// discarded (it reruns on resume), the run's end is recorded, the message says
// what was kept, the exit is 130, and a resume gives the uninterrupted results.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "engine/store/sqlite.h"
#include "tests/test_support.h"

extern char** environ;

namespace studyrun {
namespace {

using Clock = std::chrono::steady_clock;
using testing::RunStudyrun;
using testing::WriteFile;
namespace fs = std::filesystem;

int64_t Count(const std::string& db, const std::string& sql) { return testing::QueryCount(db, sql); }

// The paper's simple shaft with its very stiff contact, as
// studies/childs2007-simple-shaft-transient.yaml, at the given speeds.
std::string ShaftStudy(const std::string& name, const std::string& speeds, double duration_s, const std::string& grid) {
  std::string model = testing::SimpleShaftModelYaml();
  model.replace(model.find("    friction: 0.25\n"), 19, "    friction: 0.25\n    stiffness: 1.0e9\n");
  return "study: " + name + "\n" + model + "analyses:\n  transient:\n    speeds_rpm: " + speeds +
         "\n    duration_s: " + std::to_string(duration_s) +
         "\n    settle_fraction: 0.75\n    initial: {eccentricity: 1.0005, precession_hz: -5}\n" + grid;
}

class Interrupt : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::TempDir("interrupt"); }
  void TearDown() override { fs::remove_all(dir_); }

  // Starts `studyrun ARGS` with stdout and stderr into `err_fd` (or a log file).
  pid_t Start(const std::vector<std::string>& args, int err_fd = -1) {
    std::vector<std::string> all = {STUDYRUN_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (err_fd >= 0) {
      posix_spawn_file_actions_adddup2(&actions, err_fd, STDOUT_FILENO);
      posix_spawn_file_actions_adddup2(&actions, err_fd, STDERR_FILENO);
    } else {
      const std::string log = dir_ + "/run.log";
      posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    }
    pid_t pid = 0;
    EXPECT_EQ(posix_spawn(&pid, STUDYRUN_BINARY, &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    return pid;
  }
  // Waits (polling) until `sql` on the database gives at least 1; false after `seconds`.
  bool WaitFor(const std::string& db, const std::string& sql, double seconds) {
    const auto start = Clock::now();
    while (std::chrono::duration<double>(Clock::now() - start).count() < seconds) {
      try {
        if (fs::exists(db) && Count(db, sql) > 0) return true;
      } catch (const std::exception&) {  // the schema is not there yet
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  // Waits up to `seconds` for the process; its wait status, or -1 if it still runs.
  static int WaitExit(pid_t pid, double seconds) {
    const auto start = Clock::now();
    int status = 0;
    while (std::chrono::duration<double>(Clock::now() - start).count() < seconds) {
      if (waitpid(pid, &status, WNOHANG) == pid) return status;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }
  std::string Log() {
    std::ifstream in(dir_ + "/run.log");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::string dir_;
};

TEST_F(Interrupt, CtrlCStopsALongTransientCaseWithinSecondsAndExits130) {
  // One case, 12 speeds of 60 s: ~30 s of integration on 2 jobs, which used
  // to run to its end after SIGINT.
  WriteFile(dir_ + "/t.yaml", ShaftStudy("long", "{linspace: [200, 360, 12]}", 60, ""));
  const std::string db = dir_ + "/long.db";
  const pid_t pid = Start({"run", dir_ + "/t.yaml", "--db", db, "--jobs", "2"});
  ASSERT_TRUE(WaitFor(db, "SELECT count(*) FROM runs", 60)) << Log();
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));  // the runs are well under way
  const auto sent = Clock::now();
  kill(pid, SIGINT);
  int status = WaitExit(pid, 8);
  const double took = std::chrono::duration<double>(Clock::now() - sent).count();
  if (status == -1) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "still running 8 s after SIGINT\n" << Log();
  }
  EXPECT_LT(took, 5) << "a generous bound: it takes a fraction of a second on an idle machine";
  ASSERT_TRUE(WIFEXITED(status)) << Log();
  EXPECT_EQ(WEXITSTATUS(status), 130) << Log();
  const std::string log = Log();
  EXPECT_NE(log.find("interrupted (SIGINT): 0 cases finished by this run and stored, 1 stopped in flight and discarded; "
                     "1 of 1 cases left: run again to resume"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("; interrupted: run again to resume"), std::string::npos) << log;
  // The run's end is recorded; the unfinished case is not stored and still pending.
  EXPECT_EQ(Count(db, "SELECT count(*) FROM runs WHERE finished_at IS NOT NULL AND interrupted = 1"), 1);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM cases WHERE status = 'pending'"), 1);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM transient_runs"), 0);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM pragma_integrity_check WHERE integrity_check = 'ok'"), 1);
}

TEST_F(Interrupt, CtrlCStopsALongModalAnalysisBetweenTwoSpeeds) {
  // A fine finite-element mesh at 1201 speeds, every mode (the dense solve):
  // minutes of work, which ran to its end after SIGINT and exited 0.
  WriteFile(dir_ + "/m.yaml",
            "study: modal-stop\nmodel:\n  rotor:\n    type: finite_element\n"
            "    material: {density: 7810, youngs_modulus: 2.11e11, shear_modulus: 8.12e10}\n"
            "    sections: [{length: 0.56, diameter: 0.01, elements: 120}]\n"
            "    bearings: [{location: 0.0, stiffness: 2.0e6, damping: 40}, {location: 0.56, stiffness: 2.0e6, damping: 40}]\n"
            "    modes: 4\n    gyroscopic: true\n    contact_location: 0.366\n    radius: 0.005\n"
            "  stator: {mass: 0.5, stiffness: 1.2e5, damping: 20}\n  contact: {clearance: 0.000376, friction: 0.3}\n"
            "analyses:\n  modal: {speeds_rpm: {range: [0, 12000, 10]}, modes: 40}\n");
  const std::string db = dir_ + "/modal-stop.db";
  const pid_t pid = Start({"run", dir_ + "/m.yaml", "--db", db, "--jobs", "1"});
  ASSERT_TRUE(WaitFor(db, "SELECT count(*) FROM runs", 60)) << Log();
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  const auto sent = Clock::now();
  kill(pid, SIGINT);
  int status = WaitExit(pid, 20);
  const double took = std::chrono::duration<double>(Clock::now() - sent).count();
  if (status == -1) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "still running 20 s after SIGINT\n" << Log();
  }
  EXPECT_LT(took, 10) << "a generous bound: one speed's solve on a loaded machine";
  ASSERT_TRUE(WIFEXITED(status)) << Log();
  EXPECT_EQ(WEXITSTATUS(status), 130) << Log();
  EXPECT_EQ(Count(db, "SELECT count(*) FROM cases WHERE status = 'pending'"), 1) << Log();
  EXPECT_EQ(Count(db, "SELECT count(*) FROM modes"), 0);
}

TEST_F(Interrupt, AResumeAfterCtrlCGivesTheResultsOfAnUninterruptedRun) {
  WriteFile(dir_ + "/t.yaml", ShaftStudy("resume", "[180, 300]", 10,
                                         "sweep:\n  grid:\n    model.rotor.contact_location: [6.02, 3.01]\n"
                                         "    model.rotor.modes: [1, 3]\n"));
  ASSERT_EQ(RunStudyrun("run t.yaml --db whole.db --jobs 2 --quiet", dir_).exit_code, 0);
  // One job: stopped once the first case is stored, the second is in flight.
  const std::string db = dir_ + "/cut.db";
  const pid_t pid = Start({"run", dir_ + "/t.yaml", "--db", db, "--jobs", "1", "--quiet"});
  ASSERT_TRUE(WaitFor(db, "SELECT count(*) FROM case_results WHERE status = 'done'", 60)) << Log();
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 130) << "the run finished before the signal: " << Log();
  // Said with --quiet too: what was kept and what was discarded.
  EXPECT_NE(Log().find("stopped in flight and discarded"), std::string::npos) << Log();
  const int64_t done = Count(db, "SELECT count(*) FROM cases WHERE status = 'done'");
  EXPECT_GE(done, 1);
  EXPECT_LT(done, 4);
  EXPECT_EQ(Count(db, "SELECT count(*) FROM transient_runs"), 2 * done) << "only whole cases are stored";
  EXPECT_EQ(Count(db, "SELECT count(*) FROM runs WHERE finished_at IS NOT NULL AND interrupted = 1"), 1);

  const auto resumed = RunStudyrun("run t.yaml --db cut.db --jobs 2", dir_);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(std::to_string(done) + " already done, " + std::to_string(4 - done) + " run"),
            std::string::npos)
      << resumed.output;
  store::Database whole(dir_ + "/whole.db", store::Database::Mode::kReadWriteCreate);
  whole.Exec("ATTACH '" + db + "' AS cut");
  const std::string columns =
      "c.hash, o.status, t.speed_rpm, t.status, t.precession_hz, t.regime, t.slip_ratio, t.contact_fraction,"
      " t.mean_eccentricity, t.peak_normal_force_n, t.spectrum_backward_hz, t.steps";
  const std::string a = "SELECT " + columns + " FROM main.transient_runs t JOIN main.study_cases c USING (case_id)"
                        " JOIN main.case_results o USING (case_id)";
  const std::string b = "SELECT " + columns + " FROM cut.transient_runs t JOIN cut.study_cases c USING (case_id)"
                        " JOIN cut.case_results o USING (case_id)";
  EXPECT_EQ(whole.QueryInt("SELECT count(*) FROM (" + a + ")"), 8);
  EXPECT_EQ(whole.QueryInt("SELECT count(*) FROM (" + b + ")"), 8);
  EXPECT_EQ(whole.QueryInt("SELECT count(*) FROM (" + a + " EXCEPT " + b + ")"), 0);
  EXPECT_EQ(whole.QueryInt("SELECT count(*) FROM (" + b + " EXCEPT " + a + ")"), 0);
}

TEST_F(Interrupt, CtrlCInARefinementRoundDiscardsTheRoundAndTheResumeFindsTheSameBoundaries) {
  // sweep.refine along the speeds (tests/cli/refine_test.cc's Jeffcott study):
  // a round stopped in flight is dropped whole, since its finished runs would
  // change the next round's brackets and the budget's cut.
  WriteFile(dir_ + "/s.yaml", "study: refine\n" + testing::PaperJeffcottModelYaml() +
                                  "analyses:\n  analytic: {max_frequency_hz: 20}\n  transient:\n"
                                  "    speeds_rpm: {linspace: [30, 360, 5]}\n    duration_s: 10\n"
                                  "    initial: {from: analytic}\n"
                                  "sweep:\n  refine: {axis: analyses.transient.speeds_rpm, tolerance: 1.65, max_runs: 40}\n");
  const std::string boundaries =
      "SELECT group_concat(below_value || ' ' || above_value || ' ' || regime_below || ' ' || regime_above, '; ') "
      "FROM (SELECT * FROM regime_boundaries ORDER BY below_value)";
  ASSERT_EQ(RunStudyrun("run s.yaml --db whole.db --jobs 2 --quiet", dir_).exit_code, 0);
  const std::string db = dir_ + "/cut.db";
  const pid_t pid = Start({"run", dir_ + "/s.yaml", "--db", db, "--jobs", "2"});
  ASSERT_TRUE(WaitFor(db, "SELECT count(*) FROM case_results WHERE status = 'done'", 60)) << Log();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the first rounds
  const auto sent = Clock::now();
  kill(pid, SIGINT);
  int status = WaitExit(pid, 8);
  const double took = std::chrono::duration<double>(Clock::now() - sent).count();
  if (status == -1) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "still running 8 s after SIGINT\n" << Log();
  }
  EXPECT_LT(took, 5);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 130) << "the refinement ended before the signal: " << Log();
  EXPECT_NE(Log().find("interrupted"), std::string::npos) << Log();
  EXPECT_EQ(Count(db, "SELECT count(*) FROM runs WHERE finished_at IS NOT NULL AND interrupted = 1"), 1);
  const auto resumed = RunStudyrun("run s.yaml --db cut.db --jobs 1", dir_);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  const auto text = [&](const std::string& file) {
    store::Database d(file, store::Database::Mode::kReadOnly);
    store::Statement q(d, boundaries);
    return q.Step() ? q.Text(0) : std::string();
  };
  EXPECT_EQ(text(db), text(dir_ + "/whole.db"));
  EXPECT_FALSE(text(db).empty());
  EXPECT_EQ(Count(db, "SELECT count(*) FROM transient"), Count(dir_ + "/whole.db", "SELECT count(*) FROM transient"));
}

TEST_F(Interrupt, ASecondCtrlCAbortsAtOnce) {
  // Held between the two signals deterministically: stderr is a full pipe
  // nobody reads, so the first SIGINT's handler blocks writing its line (and
  // the run could never print its end). The second must kill it at once.
  WriteFile(dir_ + "/t.yaml", ShaftStudy("twice", "[300]", 60, ""));
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  fcntl(fds[1], F_SETFL, O_NONBLOCK);
  const std::string block(4096, 'x');
  while (write(fds[1], block.data(), block.size()) > 0) {
  }
  while (write(fds[1], block.data(), 1) > 0) {
  }
  fcntl(fds[1], F_SETFL, 0);  // the child's writes block
  const std::string db = dir_ + "/twice.db";
  const pid_t pid = Start({"run", dir_ + "/t.yaml", "--db", db, "--jobs", "1", "--quiet"}, fds[1]);
  close(fds[1]);
  ASSERT_TRUE(WaitFor(db, "SELECT count(*) FROM runs", 60));  // the handlers are installed
  kill(pid, SIGINT);
  int status = WaitExit(pid, 0.5);
  EXPECT_EQ(status, -1) << "the first SIGINT is caught, not fatal";
  const auto sent = Clock::now();
  kill(pid, SIGINT);
  if (status == -1) status = WaitExit(pid, 5);
  const double took = std::chrono::duration<double>(Clock::now() - sent).count();
  close(fds[0]);  // a process still blocked on the pipe gets EPIPE / SIGPIPE
  if (status == -1) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "still running 5 s after the second SIGINT";
  }
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << "status " << status;
  EXPECT_LT(took, 2);
}

}  // namespace
}  // namespace studyrun
