#pragma once
// `studyrun submit`: a study as a Slurm job array of shard tasks plus a merge
// job that waits for them (afterok), written as sbatch scripts and submitted.
#include <string>

namespace studyrun::cli {

struct SubmitArguments {
  std::string study_file;
  int tasks = 0;            ///< N shards, one array task each
  int cpus_per_task = 0;    ///< 0: not given, the number of cores here
  std::string partition;    ///< "" = the cluster's default
  std::string time_limit;   ///< sbatch --time, "" = the partition's default
  std::string dir;          ///< "" = slurm-<study> in the current directory
  bool dry_run = false;     ///< write and print the scripts, submit nothing
};

int Submit(const SubmitArguments& args);

/// Parses --cpus-per-task (1 to 1024); "" on success, else the message.
std::string ParseCpusPerTask(const std::string& text, int& cpus);

}  // namespace studyrun::cli
