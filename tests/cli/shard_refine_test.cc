// sweep.refine under --shard (issue 19 item 2): a shard holds every N-th case
// of the plan, not neighbouring points, and max_runs is the whole study's
// budget, so shards run their share of the base plan and refine nothing; a
// plain run of the merged database refines it, running only the cases (or
// speeds) the refinement adds. Shards + merge + run equal one machine's run.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::QueryCount;
using testing::RunShell;
using testing::RunStudyrun;
using testing::WriteFile;
namespace fs = std::filesystem;

class ShardRefine : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::TempDir("shard-refine"); }
  void TearDown() override { fs::remove_all(dir_); }
  // Every view (regime_boundaries and the all_* views included), exactly.
  std::string Views(const std::string& db) {
    const auto r = RunShell("'" STUDYRUN_SOURCE_DIR "/scripts/dump-views' " + db, dir_);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  }
  // How each case's refinement ended (a table, not a view), by content hash.
  std::string Refinements(const std::string& db) {
    return RunStudyrun("query " + db +
                           " \"SELECT c.hash, r.axis, r.tolerance, r.runs, r.budget_exhausted FROM refinements r"
                           " JOIN study_cases c USING (case_id) ORDER BY c.hash\" --csv",
                       dir_)
        .output;
  }
  // Runs shards 1..n (in the order given), merges them into m.db and runs the study on it.
  void ShardMergeAndRun(const std::string& study, const std::vector<int>& order) {
    const int n = static_cast<int>(order.size());
    std::string shards;
    for (int k : order) {
      const std::string shard = "part-" + std::to_string(k) + ".db";
      const auto r = RunStudyrun("run " + study + " --db " + shard + " --shard " + std::to_string(k) + "/" + std::to_string(n), dir_);
      ASSERT_EQ(r.exit_code, 0) << r.output;
      EXPECT_NE(r.output.find("not in a shard run"), std::string::npos) << r.output;
      EXPECT_NE(r.output.find("then `studyrun run " + study + " --db MERGED.db` refines the merged study"), std::string::npos)
          << r.output;
      EXPECT_EQ(QueryCount(dir_ + "/" + shard, "SELECT count(*) FROM refinements"), 0);
      shards += " " + shard;
    }
    const auto merged = RunStudyrun("merge m.db" + shards, dir_);
    ASSERT_EQ(merged.exit_code, 0) << merged.output;
    const auto refined = RunStudyrun("run " + study + " --db m.db", dir_);
    ASSERT_EQ(refined.exit_code, 0) << refined.output;
    EXPECT_NE(refined.output.find(" already done, 0 run (0 failed)"), std::string::npos) << refined.output;
  }
  std::string dir_;
};

TEST_F(ShardRefine, AModelAxisRefinementOfMergedShardsEqualsTheSingleMachineRun) {
  // The issue's study: 8 cases, refined along the friction factor to 26.
  WriteFile(dir_ + "/r.yaml", "study: refined\n" + testing::PaperJeffcottModelYaml() +
                                  "analyses:\n  analytic: {max_frequency_hz: 20}\n"
                                  "sweep:\n  grid:\n    model.stator.mass: [100, 200]\n"
                                  "    model.contact.friction: [0.001, 0.01, 0.1, 0.3]\n"
                                  "  refine: {axis: model.contact.friction, tolerance: 1.0e-4, max_runs: 40}\n");
  const auto whole = RunStudyrun("run r.yaml --db whole.db", dir_);
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  ASSERT_EQ(QueryCount(dir_ + "/whole.db", "SELECT count(*) FROM cases"), 26);
  ShardMergeAndRun("r.yaml", {3, 1, 2});
  EXPECT_EQ(QueryCount(dir_ + "/m.db", "SELECT count(*) FROM regime_boundaries WHERE axis = 'model.contact.friction'"), 2);
  const std::string views = Views("whole.db");
  EXPECT_EQ(Views("m.db"), views);
  EXPECT_EQ(Refinements("m.db"), Refinements("whole.db"));
  // Run again: nothing to add, and it says so. A shard run into the refined database hides nothing.
  const auto again = RunStudyrun("run r.yaml --db m.db", dir_);
  EXPECT_NE(again.output.find("refine model.contact.friction: 0 runs added in 7 rounds"), std::string::npos) << again.output;
  ASSERT_EQ(RunStudyrun("run r.yaml --db m.db --shard 2/3 --quiet", dir_).exit_code, 0);
  EXPECT_EQ(Views("m.db"), views);
}

TEST_F(ShardRefine, SubmitsMergeJobRefinesTheMergedPlan) {
  // The job scripts run by hand as Slurm runs them: the array's tasks, then the merge job.
  WriteFile(dir_ + "/r.yaml", "study: submitted\n" + testing::PaperJeffcottModelYaml() +
                                  "analyses:\n  analytic: {max_frequency_hz: 20}\n"
                                  "sweep:\n  grid:\n    model.stator.mass: [100, 200]\n"
                                  "    model.contact.friction: [0.001, 0.01, 0.1, 0.3]\n"
                                  "  refine: {axis: model.contact.friction, tolerance: 1.0e-4, max_runs: 40}\n");
  ASSERT_EQ(RunStudyrun("run r.yaml --db whole.db --quiet", dir_).exit_code, 0);
  const auto dry = RunStudyrun("submit r.yaml --tasks 2 --cpus-per-task 2 --dir jobs --dry-run", dir_);
  ASSERT_EQ(dry.exit_code, 0) << dry.output;
  const std::string merge_job = dry.output.substr(dry.output.find("submitted-merge.sbatch"));
  EXPECT_NE(merge_job.find("#SBATCH --cpus-per-task=2"), std::string::npos) << merge_job;
  for (const char* k : {"2", "1"})
    ASSERT_EQ(RunShell(std::string("SLURM_ARRAY_TASK_ID=") + k + " SLURM_CPUS_PER_TASK=2 bash jobs/submitted-shards.sbatch", dir_)
                  .exit_code,
              0);
  const auto merged = RunShell("SLURM_CPUS_PER_TASK=2 bash jobs/submitted-merge.sbatch", dir_);
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  const std::string boundaries =
      "SELECT c.hash, b.below_value, b.above_value, b.regime_below, b.regime_above, b.within_tolerance"
      " FROM regime_boundaries b JOIN cases c USING (case_id) ORDER BY c.hash";
  EXPECT_EQ(RunStudyrun("query jobs/submitted.db \"" + boundaries + "\" --csv", dir_).output,
            RunStudyrun("query whole.db \"" + boundaries + "\" --csv", dir_).output);
  EXPECT_EQ(Refinements("jobs/submitted.db"), Refinements("whole.db"));
  EXPECT_EQ(QueryCount(dir_ + "/jobs/submitted.db", "SELECT count(*) FROM cases WHERE status = 'done'"), 26);
  // A study without sweep.refine keeps the plain merge job.
  WriteFile(dir_ + "/p.yaml", "study: plain\n" + testing::PaperJeffcottModelYaml() +
                                  "analyses:\n  analytic: {max_frequency_hz: 20}\n");
  const auto plain = RunStudyrun("submit p.yaml --tasks 2 --cpus-per-task 2 --dir plain --dry-run", dir_);
  const std::string plain_merge = plain.output.substr(plain.output.find("plain-merge.sbatch"));
  EXPECT_NE(plain_merge.find("#SBATCH --cpus-per-task=1"), std::string::npos) << plain_merge;
  EXPECT_EQ(plain_merge.find(" run "), std::string::npos) << plain_merge;
}

TEST_F(ShardRefine, ASpeedRefinementWhoseBudgetRunsOutGivesTheSingleMachineBrackets) {
  // max_runs 6 for the whole study: a shard spending it alone would add 6 runs of its own.
  WriteFile(dir_ + "/s.yaml", "study: speeds\n" + testing::PaperJeffcottModelYaml() + R"(analyses:
  analytic: {max_frequency_hz: 20}
  transient:
    speeds_rpm: {linspace: [30, 360, 5]}
    duration_s: 4
    initial: {from: analytic}
sweep:
  grid:
    model.contact.friction: [0.2, 0.3]
  refine: {axis: analyses.transient.speeds_rpm, tolerance: 1.65, max_runs: 6}
)");
  const auto whole = RunStudyrun("run s.yaml --db whole.db", dir_);
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  ASSERT_NE(whole.output.find("max_runs = 6 spent"), std::string::npos) << whole.output;
  ShardMergeAndRun("s.yaml", {2, 1});
  EXPECT_EQ(QueryCount(dir_ + "/m.db", "SELECT count(*) FROM transient"), 2 * 5 + 6);
  EXPECT_EQ(Views("m.db"), Views("whole.db"));
  EXPECT_EQ(Refinements("m.db"), Refinements("whole.db"));
}

}  // namespace
}  // namespace studyrun
