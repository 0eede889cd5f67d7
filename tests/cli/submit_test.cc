// `studyrun submit` as an attacker or an unlucky user meets it (issue 19,
// items 10, 11 and 16): values with newlines, quotes, '#', '$(...)' and '%'
// reach the job scripts; sbatch prints notes before its job id, prints no id,
// or refuses the merge job after the array job went in. A fake `sbatch` on
// PATH stands in for Slurm: it logs its arguments, one per line.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::RunShell;
using testing::RunStudyrun;
using testing::WriteFile;
namespace fs = std::filesystem;

class Submit : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::TempDir("submit");
    WriteFile(dir_ + "/s.yaml", "study: jobs\n" + testing::PaperJeffcottModelYaml() +
                                    "analyses:\n  analytic: {max_frequency_hz: 20}\n"
                                    "sweep:\n  grid:\n    model.contact.friction: [0.1, 0.2, 0.3]\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A fake sbatch: logs its argv (then "--") to sbatch.log and prints what
  // the test asks: $ARRAY_OUT for the array job, $MERGE_OUT for the merge job
  // (the call with --dependency), or fails that call when $MERGE_FAILS is set.
  void FakeSbatch() {
    fs::create_directories(dir_ + "/bin");
    WriteFile(dir_ + "/bin/sbatch",
              "#!/bin/sh\n"
              "for a in \"$@\"; do printf '%s\\n' \"$a\" >> \"$SBATCH_LOG\"; done; echo -- >> \"$SBATCH_LOG\"\n"
              "case \"$*\" in\n"
              "  *--dependency=*) if [ -n \"$MERGE_FAILS\" ]; then echo 'sbatch: error: Batch job submission failed' >&2;"
              " exit 1; fi; printf '%b' \"$MERGE_OUT\" ;;\n"
              "  *) printf '%b' \"$ARRAY_OUT\" ;;\n"
              "esac\n");
    fs::permissions(dir_ + "/bin/sbatch", fs::perms::owner_all);
  }
  testing::CommandResult SubmitWithFake(const std::string& env, const std::string& args = "--tasks 2 --dir jobs") {
    FakeSbatch();
    return RunShell("PATH=\"$PWD/bin:$PATH\" SBATCH_LOG=\"$PWD/sbatch.log\" " + env + " \"$STUDYRUN\" submit s.yaml " + args,
                    dir_);
  }
  std::vector<std::string> SbatchCalls() {
    std::ifstream in(dir_ + "/sbatch.log");
    std::vector<std::string> calls;
    std::string line, call;
    while (std::getline(in, line)) {
      if (line == "--") {
        calls.push_back(call);
        call.clear();
      } else {
        call += (call.empty() ? "" : " ") + line;
      }
    }
    return calls;
  }
  std::string dir_;
};

// The words sbatch makes of an #SBATCH line (src/sbatch/opt.c,
// _get_argument): a word ends at a blank unless quoted (' or "), the quotes
// go, a backslash escapes the next character (inside quotes too), and an
// unquoted '#' ends the line.
std::vector<std::string> SbatchWords(const std::string& line) {
  std::vector<std::string> words;
  size_t i = std::string("#SBATCH").size();
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i >= line.size()) break;
    std::string word;
    char quote = 0;
    bool escaped = false;
    for (; i < line.size() && (quote || !std::isspace(static_cast<unsigned char>(line[i]))); ++i) {
      const char c = line[i];
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
        continue;
      } else if (quote) {
        if (c == quote) {
          quote = 0;
          continue;
        }
      } else if (c == '"' || c == '\'') {
        quote = c;
        continue;
      } else if (c == '#') {
        return words;
      }
      word += c;
    }
    EXPECT_EQ(quote, 0) << "unmatched quote in " << line;
    words.push_back(word);
  }
  return words;
}

// Every option sbatch reads from a job script.
std::vector<std::string> SbatchOptions(const std::string& script_path) {
  std::ifstream in(script_path);
  std::vector<std::string> options;
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("#SBATCH", 0) == 0)
      for (const auto& w : SbatchWords(line)) options.push_back(w);
  return options;
}

// A word for the shell: single-quoted, a quote inside as '\''.
std::string Sh(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool Has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

TEST_F(Submit, AControlCharacterInAnyValueThatReachesAScriptIsRefusedAndNothingIsWritten) {
  // Before: `--partition $'debug\ntouch X'` wrote "touch X" as a line of the job script.
  const std::vector<std::pair<std::string, std::string>> attacks = {
      {"--partition", "debug\ntouch X"}, {"--time", "01:00:00\ntouch X"}, {"--dir", "jobs\ntouch X"},
      {"--partition", "debug\rx"},       {"--time", "1:00\t"},            {"--dir", std::string("jobs\x7f")},
  };
  for (const auto& [option, value] : attacks) {
    const auto r = RunShell("\"$STUDYRUN\" submit s.yaml --tasks 2 --dry-run " + option + " " + Sh(value), dir_);
    EXPECT_EQ(r.exit_code, 2) << option << ": " << r.output;
    EXPECT_NE(r.output.find("error: " + option + " '"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("control character"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  }
  // The study file's own path reaches the scripts too.
  fs::create_directories(dir_ + "/a\nb");
  fs::copy_file(dir_ + "/s.yaml", dir_ + "/a\nb/s.yaml");
  const auto study = RunShell("\"$STUDYRUN\" submit " + Sh("a\nb/s.yaml") + " --tasks 2 --dir jobs --dry-run", dir_);
  EXPECT_EQ(study.exit_code, 2) << study.output;
  EXPECT_NE(study.output.find("STUDY"), std::string::npos) << study.output;
  // The default job folder, under a current directory with a newline in its name.
  const auto cwd = RunShell("cd " + Sh("a\nb") + " && \"$STUDYRUN\" submit s.yaml --tasks 2 --dry-run", dir_);
  EXPECT_EQ(cwd.exit_code, 2) << cwd.output;
  EXPECT_NE(cwd.output.find("current directory"), std::string::npos) << cwd.output;
  // A '\' in the job folder turns off Slurm's patterns: the tasks would share one log.
  const auto backslash = RunShell("\"$STUDYRUN\" submit s.yaml --tasks 2 --dry-run --dir 'jobs\\x'", dir_);
  EXPECT_EQ(backslash.exit_code, 2) << backslash.output;
  EXPECT_NE(backslash.output.find("error: --dir '" + dir_ + "/jobs\\x' holds a '\\'"), std::string::npos) << backslash.output;
  std::vector<std::string> left;
  for (const auto& e : fs::recursive_directory_iterator(dir_)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"a\nb", "s.yaml", "s.yaml"})) << "nothing written";
}

TEST_F(Submit, EveryValueIsQuotedForSbatchAndForBash) {
  // Blanks, both quotes, '#', '$(...)', '%' and '\': sbatch must read each value
  // whole, bash must run none of it, and the tasks and the merge must work.
  const std::string folder = "job s'\"#$(touch Y)%a";
  const std::string partition = "de\"b ug#x'y\\";
  const auto r = RunShell("\"$STUDYRUN\" submit s.yaml --tasks 2 --cpus-per-task 1 --dry-run --dir " + Sh(folder) +
                              " --partition " + Sh(partition) + " --time '1:00 #'",
                          dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string jobs = dir_ + "/" + folder;
  for (const char* script : {"jobs-shards.sbatch", "jobs-merge.sbatch"}) {
    const auto options = SbatchOptions(jobs + "/" + script);
    EXPECT_TRUE(Has(options, "--partition=" + partition)) << script << "\n" << r.output;
    EXPECT_TRUE(Has(options, "--time=1:00 #")) << script << "\n" << r.output;
    EXPECT_TRUE(Has(options, "--chdir=" + jobs)) << script << "\n" << r.output;
  }
  const auto shards = SbatchOptions(jobs + "/jobs-shards.sbatch");
  EXPECT_TRUE(Has(shards, "--array=1-2"));
  EXPECT_TRUE(Has(shards, "--cpus-per-task=1"));
  // The log names are Slurm file-name patterns: the folder's '%' doubled
  // (tested on Slurm 22.05: "%a" in a folder's name became the task id).
  EXPECT_TRUE(Has(shards, "--output=" + dir_ + "/job s'\"#$(touch Y)%%a/logs/shard-%a.out")) << r.output;
  EXPECT_TRUE(Has(SbatchOptions(jobs + "/jobs-merge.sbatch"), "--output=" + dir_ + "/job s'\"#$(touch Y)%%a/logs/merge.out"));
  // bash runs the scripts as Slurm would (in the job folder).
  for (const char* task : {"1", "2"}) {
    const auto t = RunShell("cd " + Sh(folder) + " && SLURM_ARRAY_TASK_ID=" + task + " bash jobs-shards.sbatch", dir_);
    EXPECT_EQ(t.exit_code, 0) << t.output;
  }
  const auto m = RunShell("cd " + Sh(folder) + " && bash jobs-merge.sbatch", dir_);
  EXPECT_EQ(m.exit_code, 0) << m.output;
  EXPECT_EQ(testing::QueryCount(jobs + "/jobs.db", "SELECT count(*) FROM cases WHERE status = 'done'"), 3);
  for (const auto& e : fs::recursive_directory_iterator(dir_)) EXPECT_NE(e.path().filename(), "Y") << e.path();
}

TEST_F(Submit, SbatchRunsWithoutAShellAndTheJobIdIsItsLastLine) {
  // Before: sbatch's whole output went into the second command line through a
  // shell, and `note: $(touch X)` ran touch.
  const auto r = SubmitWithFake("ARRAY_OUT='note: $(touch X)\\n4242;cluster\\n' MERGE_OUT='`touch X`\\n4243\\n'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("array job 4242 (2 shard tasks), merge job 4243 (afterok:4242)"), std::string::npos) << r.output;
  for (const auto& e : fs::recursive_directory_iterator(dir_)) EXPECT_NE(e.path().filename(), "X") << e.path();
  const auto calls = SbatchCalls();
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(calls[0], "--parsable " + dir_ + "/jobs/jobs-shards.sbatch");
  EXPECT_EQ(calls[1], "--parsable --dependency=afterok:4242 " + dir_ + "/jobs/jobs-merge.sbatch");
}

TEST_F(Submit, WhenTheMergeJobIsRefusedItSaysTheArrayJobIsQueuedAndHowToCancelIt) {
  const auto r = SubmitWithFake("ARRAY_OUT='4242\\n' MERGE_FAILS=1");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("sbatch: error: Batch job submission failed"), std::string::npos) << "sbatch's own words";
  EXPECT_NE(r.output.find("the array job 4242 was already submitted"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("scancel 4242"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("merge '"), std::string::npos) << "the merge command to run by hand: " << r.output;
  EXPECT_EQ(SbatchCalls().size(), 2u);
}

TEST_F(Submit, AnOutputWithoutAJobIdSubmitsNoMergeJob) {
  for (const char* out : {"Submitted batch job 12; rm -rf x\\n", "\\n", "12 13\\n", "-12\\n", ";cluster\\n"}) {
    fs::remove(dir_ + "/sbatch.log");
    const auto r = SubmitWithFake(std::string("ARRAY_OUT='") + out + "'");
    EXPECT_EQ(r.exit_code, 3) << out << ": " << r.output;
    EXPECT_NE(r.output.find("is not a job id"), std::string::npos) << r.output;
    EXPECT_EQ(SbatchCalls().size(), 1u) << "no merge job: " << out;
  }
  // Refused outright: nothing was submitted, and it says so.
  fs::remove(dir_ + "/sbatch.log");
  FakeSbatch();
  WriteFile(dir_ + "/bin/sbatch", "#!/bin/sh\necho 'sbatch: error: invalid partition' >&2\nexit 1\n");
  const auto refused = RunShell("PATH=\"$PWD/bin:$PATH\" \"$STUDYRUN\" submit s.yaml --tasks 2 --dir jobs", dir_);
  EXPECT_EQ(refused.exit_code, 3) << refused.output;
  EXPECT_NE(refused.output.find("invalid partition"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("nothing was submitted"), std::string::npos) << refused.output;
}

TEST_F(Submit, CpusPerTaskBelowOneIsRefused) {
  // Before: 0 and -3 were accepted (0 silently meant "the cores here").
  for (const char* cpus : {"0", "-3", "abc", "2x", "100000"}) {
    const auto r = RunStudyrun(std::string("submit s.yaml --tasks 2 --dir jobs --dry-run --cpus-per-task ") + cpus, dir_);
    EXPECT_EQ(r.exit_code, 2) << cpus << ": " << r.output;
    EXPECT_NE(r.output.find("--cpus-per-task must be a whole number of cores from 1 to 1024"), std::string::npos)
        << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ + "/jobs"));
  EXPECT_EQ(RunStudyrun("submit s.yaml --tasks 2 --dir jobs --dry-run --cpus-per-task 3", dir_).exit_code, 0);
}

}  // namespace
}  // namespace studyrun
