#include "engine/cli/submit.h"

#include <omp.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "engine/cli/commands.h"
#include "engine/study/plan.h"
#include "engine/study/study_reader.h"

namespace studyrun::cli {

namespace {

namespace fs = std::filesystem;

std::string Quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string SelfPath() {
  std::error_code error;
  const auto self = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string("studyrun") : self.string();
}

// Runs a command, returns its standard output (trimmed) and exit status.
std::pair<int, std::string> Capture(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, ""};
  std::string out;
  std::array<char, 512> buffer{};
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  const int status = pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

bool OnPath(const std::string& program) {
  return Capture("command -v " + program + " >/dev/null 2>&1 && echo yes").second == "yes";
}

}  // namespace

int Submit(const SubmitArguments& args) {
  study::Study s;
  size_t cases = 0;
  try {
    s = study::ReadStudyFile(args.study_file);
    cases = study::Plan(s).size();
  } catch (const study::InputError& e) {
    for (const auto& d : e.diagnostics()) std::cerr << "error: " << study::Format(d) << "\n";
    return kExitInvalidInput;
  }
  if (args.tasks < 1 || args.tasks > 1'000'000) {
    std::cerr << "error: --tasks must be a whole number from 1 to 1000000\n";
    return kExitInvalidInput;
  }
  const int cpus = args.cpus_per_task > 0 ? args.cpus_per_task : omp_get_num_procs();
  const fs::path dir = fs::absolute(args.dir.empty() ? "slurm-" + s.name : args.dir);
  const std::string study = fs::absolute(args.study_file).string(), self = SelfPath();
  const std::string shards = (dir / "shards").string(), logs = (dir / "logs").string();
  const std::string merged = (dir / (s.name + ".db")).string();
  std::error_code error;
  fs::create_directories(shards, error);
  fs::create_directories(logs, error);
  if (error) {
    std::cerr << "error: " << dir.string() << ": cannot create the job folder: " << error.message() << "\n";
    return kExitEnvironment;
  }
  // #SBATCH lines are read by sbatch, not a shell: their paths go unquoted.
  auto header = [&](const std::string& name) {
    std::string h = fmt::format("#!/bin/bash\n#SBATCH --job-name={}\n", name);
    if (!args.partition.empty()) h += "#SBATCH --partition=" + args.partition + "\n";
    if (!args.time_limit.empty()) h += "#SBATCH --time=" + args.time_limit + "\n";
    return h;
  };
  // Each task writes its own shard database; a task run again resumes it.
  const std::string array_script = header(s.name + "-shards") +
      fmt::format("#SBATCH --array=1-{0}\n#SBATCH --cpus-per-task={1}\n#SBATCH --output={8}/shard-%a.out\n"
                  "# {3} cases in {0} shards: task K runs the cases whose plan index is K-1 mod {0}.\n"
                  "set -euo pipefail\n"
                  "exec {4} run {5} --shard \"$SLURM_ARRAY_TASK_ID/{0}\" --jobs \"${{SLURM_CPUS_PER_TASK:-1}}\" \\\n"
                  "  --db {6}/{7}-shard-\"$SLURM_ARRAY_TASK_ID\"-of-{0}.db --quiet\n",
                  args.tasks, cpus, Quoted(logs), cases, Quoted(self), Quoted(study), Quoted(shards), s.name, logs);
  // sweep.refine: a shard refines nothing, so the merge job refines the
  // merged plan after merging (one task with the shards' cores).
  const std::string refine_step =
      !s.refine ? ""
                : fmt::format("# sweep.refine: the shards refined nothing; this refines the merged plan (only its new cases run).\n"
                              "exec {} run {} --db {} --jobs \"${{SLURM_CPUS_PER_TASK:-1}}\" --quiet\n",
                              Quoted(self), Quoted(study), Quoted(merged));
  const std::string merge_script = header(s.name + "-merge") +
      fmt::format("#SBATCH --cpus-per-task={7}\n#SBATCH --output={6}/merge.out\n"
                  "# Runs once every shard task succeeded (afterok); merging again adds late shards.\n"
                  "set -euo pipefail\n"
                  "{8}{1} merge {2} {3}/{4}-shard-*-of-{5}.db\n{9}",
                  Quoted(logs), Quoted(self), Quoted(merged), Quoted(shards), s.name, args.tasks, logs,
                  s.refine ? cpus : 1, s.refine ? "" : "exec ", refine_step);
  const std::string array_path = (dir / (s.name + "-shards.sbatch")).string();
  const std::string merge_path = (dir / (s.name + "-merge.sbatch")).string();
  std::ofstream(array_path) << array_script;
  std::ofstream(merge_path) << merge_script;
  if (args.dry_run) {
    std::cout << "# " << array_path << "\n" << array_script << "\n# " << merge_path << "\n" << merge_script;
    std::cout << fmt::format("\n# submit with: sbatch --parsable {}  then  sbatch --dependency=afterok:<id> {}\n",
                             Quoted(array_path), Quoted(merge_path));
    return kExitOk;
  }
  if (!OnPath("sbatch")) {
    std::cerr << "error: sbatch not found: studyrun submit needs Slurm's client commands (Debian: apt-get install "
                 "slurm-client, on a machine of the cluster). Without a scheduler, run `studyrun run "
              << args.study_file << " --shard K/" << args.tasks << "` for each K and `studyrun merge` the shards.\n";
    return kExitEnvironment;
  }
  const auto array = Capture("sbatch --parsable " + Quoted(array_path));
  if (array.first != 0 || array.second.empty()) {
    std::cerr << "error: sbatch refused " << array_path << ": " << array.second << "\n";
    return kExitEnvironment;
  }
  const std::string array_id = array.second.substr(0, array.second.find(';'));
  const auto merge = Capture("sbatch --parsable --dependency=afterok:" + array_id + " " + Quoted(merge_path));
  if (merge.first != 0 || merge.second.empty()) {
    std::cerr << "error: sbatch refused " << merge_path << ": " << merge.second << "\n";
    return kExitEnvironment;
  }
  const std::string merge_id = merge.second.substr(0, merge.second.find(';'));
  std::cout << fmt::format("array job {} ({} shard tasks), merge job {} (afterok:{}) -> {}\n", array_id, args.tasks,
                           merge_id, array_id, merged);
  std::cout << fmt::format("watch: squeue -j {},{}    shards: studyrun status {}/*.db\n", array_id, merge_id, shards);
  return kExitOk;
}

}  // namespace studyrun::cli
