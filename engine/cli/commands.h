#pragma once
// The studyrun sub-commands. Each returns the process exit code of the
// contract: 0 all done, 1 finished with failed cases, 2 invalid input
// (nothing written), 3 the environment refused (the database is not
// studyrun's, locked by another run, on a full disk or read-only, ...: the
// message names the file), 130 / 143 interrupted by SIGINT / SIGTERM (the
// finished cases stored, a case stopped in flight discarded).
#include <string>
#include <vector>

namespace studyrun::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailures = 1;
inline constexpr int kExitInvalidInput = 2;
inline constexpr int kExitEnvironment = 3;
inline constexpr int kExitInterrupted = 128;  ///< plus the signal number

struct RunArguments {
  std::string study_file;
  std::string database;  ///< "" = <study>.db in the current directory
  int jobs = 0;          ///< 0 = number of cores
  bool quiet = false;
  std::string shard;     ///< "K/N": run the cases whose plan index is K-1 mod N ("" = all)
  bool add_study = false;     ///< allow a database that holds other studies
  bool retry_failed = false;  ///< rerun cases that failed under this same build
};

/// Parses --shard K/N (1 <= K <= N); "" on success, else the message.
std::string ParseShard(const std::string& text, size_t& index, size_t& count);

/// Largest --jobs accepted: more threads than 4 per core only compete for them.
int MaxJobs();
/// Parses --jobs (0 = number of cores); "" on success, else the message.
std::string ParseJobs(const std::string& text, int& jobs);

int Run(const RunArguments& args);
int PlanCommand(const std::string& study_file, int rows, bool json = false);
int Status(const std::vector<std::string>& databases);
int MergeCommand(const std::string& output, const std::vector<std::string>& shards);
int Query(const std::string& database, const std::string& sql, bool csv);

}  // namespace studyrun::cli
