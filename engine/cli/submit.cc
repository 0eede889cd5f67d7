#include "engine/cli/submit.h"

#include <omp.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "engine/cli/commands.h"
#include "engine/cli/program.h"
#include "engine/run/preflight.h"
#include "engine/study/plan.h"
#include "engine/study/study_reader.h"

namespace studyrun::cli {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxCpusPerTask = 1024;  // run --jobs accepts at most 1024 threads

// A word of a bash line: single-quoted, a quote inside as '\''.
std::string ShellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A value of an #SBATCH line. sbatch splits these lines itself (no shell):
// a word ends at a blank unless quoted, an unquoted '#' starts a comment, and
// a backslash escapes the next character, inside quotes too. So: double
// quotes, with '\' and '"' escaped. A newline cannot be quoted at all (it ends
// the line, and bash runs the next one): values holding one are refused first.
std::string SbatchQuoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\\' || c == '"') out += '\\';
    out += c;
  }
  return out + "\"";
}

bool HasControlCharacter(const std::string& s) {
  for (const char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return true;
  return false;
}

std::string SelfPath() {
  std::error_code error;
  const auto self = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string("studyrun") : self.string();
}

// sbatch --parsable prints "id" or "id;cluster" on its last line (a site's
// plugins may print notes before it): the id, if that line holds one.
std::optional<std::string> JobId(const std::string& output) {
  std::string line;
  size_t end = output.size();
  while (end > 0 && line.empty()) {
    const size_t begin = output.rfind('\n', end - 1);
    const size_t from = begin == std::string::npos ? 0 : begin + 1;
    line = output.substr(from, end - from);
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    end = begin == std::string::npos ? 0 : begin;
  }
  const std::string id = line.substr(0, line.find(';'));
  if (id.empty() || id.size() > 20) return std::nullopt;
  for (const char c : id)
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
  return id;
}

std::string Trimmed(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

}  // namespace

std::string ParseCpusPerTask(const std::string& text, int& cpus) {
  size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || value < 1 || value > kMaxCpusPerTask)
    return fmt::format("--cpus-per-task must be a whole number of cores from 1 to {} (each task's --jobs), got '{}'",
                       kMaxCpusPerTask, Printable(text));
  cpus = static_cast<int>(value);
  return {};
}

int Submit(const SubmitArguments& args) {
  study::Study s;
  size_t cases = 0;
  try {
    s = study::ReadStudyFile(args.study_file);
    const study::Plan plan(s);
    run::Preflight(plan);  // what `run` would refuse, refused before anything is submitted
    cases = plan.size();
  } catch (const study::InputError& e) {
    for (const auto& d : e.diagnostics()) std::cerr << "error: " << study::Format(d) << "\n";
    return kExitInvalidInput;
  }
  if (args.tasks < 1 || args.tasks > 1'000'000) {
    std::cerr << "error: --tasks must be a whole number from 1 to 1000000\n";
    return kExitInvalidInput;
  }
  if (args.cpus_per_task < 0 || args.cpus_per_task > kMaxCpusPerTask) {
    std::cerr << fmt::format("error: --cpus-per-task must be a whole number of cores from 1 to {}, got {}\n",
                             kMaxCpusPerTask, args.cpus_per_task);
    return kExitInvalidInput;
  }
  const int cpus = args.cpus_per_task > 0 ? args.cpus_per_task : omp_get_num_procs();
  std::error_code error;
  const fs::path dir = fs::absolute(args.dir.empty() ? "slurm-" + s.name : args.dir, error);
  const std::string study = fs::absolute(args.study_file, error).string(), self = SelfPath();
  // Every value below reaches a job script. A control character (a newline
  // above all) cannot be carried by an #SBATCH line: refuse it, naming where
  // it came from, before anything is written.
  const std::pair<const char*, std::string> values[] = {
      {"--partition", args.partition},
      {"--time", args.time_limit},
      {"--dir", args.dir},
      {"--dir (the job folder, from the current directory)", dir.string()},
      {"STUDY (the study file's path)", study},
      {"the studyrun binary's own path", self},
  };
  for (const auto& [what, value] : values) {
    if (HasControlCharacter(value)) {
      std::cerr << fmt::format(
          "error: {} '{}' holds a control character: a Slurm job script cannot carry it (a newline would end "
          "the #SBATCH line and become a command); nothing was written\n",
          what, Printable(value));
      return kExitInvalidInput;
    }
  }
  // Slurm reads the log names as patterns (%a: the task), the folder's part
  // too: a '%' is written %%, but a '\' turns every pattern off (the tasks
  // would share one log, tested on Slurm 22.05).
  if (dir.string().find('\\') != std::string::npos) {
    std::cerr << fmt::format("error: --dir '{}' holds a '\\': Slurm would then read the log names literally (a '\\' "
                             "turns off its %a patterns); choose a job folder without one; nothing was written\n",
                             dir.string());
    return kExitInvalidInput;
  }
  const std::string shards = (dir / "shards").string(), logs = (dir / "logs").string();
  const std::string merged = (dir / (s.name + ".db")).string();
  fs::create_directories(shards, error);
  fs::create_directories(logs, error);
  if (error) {
    std::cerr << "error: " << dir.string() << ": cannot create the job folder: " << error.message() << "\n";
    return kExitEnvironment;
  }
  std::string log_pattern;  // the logs folder as a Slurm file-name pattern
  for (const char c : logs) log_pattern += c == '%' ? std::string("%%") : std::string(1, c);
  // #SBATCH values are quoted for sbatch's own splitting (SbatchQuoted); the
  // jobs run in the job folder (--chdir).
  auto header = [&](const std::string& name) {
    std::string h = fmt::format("#!/bin/bash\n#SBATCH --job-name={}\n#SBATCH --chdir={}\n", SbatchQuoted(name),
                                SbatchQuoted(dir.string()));
    if (!args.partition.empty()) h += "#SBATCH --partition=" + SbatchQuoted(args.partition) + "\n";
    if (!args.time_limit.empty()) h += "#SBATCH --time=" + SbatchQuoted(args.time_limit) + "\n";
    return h;
  };
  // Each task writes its own shard database; a task run again resumes it.
  // Shell words are single-quoted; only the task id and the glob are not.
  const std::string shard_prefix = shards + "/" + s.name + "-shard-", shard_suffix = fmt::format("-of-{}.db", args.tasks);
  const std::string array_script = header(s.name + "-shards") +
      fmt::format("#SBATCH --array=1-{0}\n#SBATCH --cpus-per-task={1}\n#SBATCH --output={7}\n"
                  "# {2} cases in {0} shards: task K runs the cases whose plan index is K-1 mod {0}.\n"
                  "set -euo pipefail\n"
                  "exec {3} run {4} --shard \"$SLURM_ARRAY_TASK_ID/{0}\" --jobs \"${{SLURM_CPUS_PER_TASK:-1}}\" \\\n"
                  "  --db {5}\"$SLURM_ARRAY_TASK_ID\"{6} --quiet\n",
                  args.tasks, cpus, cases, ShellQuoted(self), ShellQuoted(study), ShellQuoted(shard_prefix),
                  ShellQuoted(shard_suffix), SbatchQuoted(log_pattern + "/shard-%a.out"));
  const std::string merge_command =
      fmt::format("{} merge {} {}*{}", ShellQuoted(self), ShellQuoted(merged), ShellQuoted(shard_prefix), ShellQuoted(shard_suffix));
  // sweep.refine: a shard refines nothing, so the merge job refines the
  // merged plan after merging (one task with the shards' cores).
  const std::string refine_step =
      !s.refine ? ""
                : fmt::format("# sweep.refine: the shards refined nothing; this refines the merged plan (only its new cases run).\n"
                              "exec {} run {} --db {} --jobs \"${{SLURM_CPUS_PER_TASK:-1}}\" --quiet\n",
                              ShellQuoted(self), ShellQuoted(study), ShellQuoted(merged));
  const std::string merge_script = header(s.name + "-merge") +
      fmt::format("#SBATCH --cpus-per-task={}\n#SBATCH --output={}\n"
                  "# Runs once every shard task succeeded (afterok); merging again adds late shards.\n"
                  "set -euo pipefail\n"
                  "{}{}\n{}",
                  s.refine ? cpus : 1, SbatchQuoted(log_pattern + "/merge.out"), s.refine ? "" : "exec ", merge_command,
                  refine_step);
  const std::string array_path = (dir / (s.name + "-shards.sbatch")).string();
  const std::string merge_path = (dir / (s.name + "-merge.sbatch")).string();
  std::ofstream(array_path) << array_script;
  std::ofstream(merge_path) << merge_script;
  if (args.dry_run) {
    std::cout << "# " << array_path << "\n" << array_script << "\n# " << merge_path << "\n" << merge_script;
    std::cout << fmt::format("\n# submit with: sbatch --parsable {}  then  sbatch --dependency=afterok:<id> {}\n",
                             ShellQuoted(array_path), ShellQuoted(merge_path));
    return kExitOk;
  }
  // sbatch runs without a shell (argv): nothing it prints is ever parsed as a command.
  const auto array = RunProgram({"sbatch", "--parsable", array_path});
  if (!array.started && array.spawn_error != ENOENT) {
    std::cerr << "error: cannot run sbatch: " << std::strerror(array.spawn_error) << "; nothing was submitted\n";
    return kExitEnvironment;
  }
  if (!array.started) {
    std::cerr << "error: sbatch not found: studyrun submit needs Slurm's client commands (Debian: apt-get install "
                 "slurm-client, on a machine of the cluster). Without a scheduler, run `studyrun run "
              << args.study_file << " --shard K/" << args.tasks << "` for each K and `studyrun merge` the shards.\n";
    return kExitEnvironment;
  }
  const auto array_id = JobId(array.output);
  if (array.exit_code != 0) {
    std::cerr << fmt::format("error: sbatch refused {} (exit {}){}; nothing was submitted\n", array_path,
                             array.exit_code, Trimmed(array.output).empty() ? "" : ": " + Printable(Trimmed(array.output)));
    return kExitEnvironment;
  }
  if (!array_id) {
    std::cerr << fmt::format("error: sbatch accepted {} but its last line '{}' is not a job id: the array job may be "
                             "queued (see squeue --me); the merge job was not submitted\n",
                             array_path, Printable(Trimmed(array.output)));
    return kExitEnvironment;
  }
  const auto merge = RunProgram({"sbatch", "--parsable", "--dependency=afterok:" + *array_id, merge_path});
  const auto merge_id = merge.started && merge.exit_code == 0 ? JobId(merge.output) : std::nullopt;
  if (!merge_id) {
    const std::string why =
        !merge.started ? "could not start sbatch again"
        : merge.exit_code != 0
            ? fmt::format("sbatch refused {} (exit {}){}", merge_path, merge.exit_code,
                          Trimmed(merge.output).empty() ? "" : ": " + Printable(Trimmed(merge.output)))
            : fmt::format("sbatch printed no job id for {} (last line '{}'; see squeue --me)", merge_path,
                          Printable(Trimmed(merge.output)));
    std::cerr << fmt::format(
        "error: {}; the array job {} was already submitted: cancel it with `scancel {}`, or let it run and merge its "
        "shards yourself once it is done: {}\n",
        why, *array_id, *array_id,
        s.refine ? fmt::format("{}, then (sweep.refine) {} run {} --db {}", merge_command, ShellQuoted(self), ShellQuoted(study),
                               ShellQuoted(merged))
                 : merge_command);
    return kExitEnvironment;
  }
  std::cout << fmt::format("array job {} ({} shard tasks), merge job {} (afterok:{}) -> {}\n", *array_id, args.tasks,
                           *merge_id, *array_id, merged);
  std::cout << fmt::format("watch: squeue -j {},{}    shards: studyrun status {}/*.db\n", *array_id, *merge_id,
                           ShellQuoted(shards));
  return kExitOk;
}

}  // namespace studyrun::cli
