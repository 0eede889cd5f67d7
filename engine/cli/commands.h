#pragma once
// The studyrun sub-commands. Each returns the process exit code of the
// contract: 0 all done, 1 finished with failures (or a runtime error),
// 2 invalid input (nothing written).
#include <string>

namespace studyrun::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailures = 1;
inline constexpr int kExitInvalidInput = 2;

struct RunArguments {
  std::string study_file;
  std::string database;  ///< "" = <study>.db in the current directory
  int jobs = 0;          ///< 0 = number of cores
  bool quiet = false;
};

int Run(const RunArguments& args);
int PlanCommand(const std::string& study_file, int rows);
int Status(const std::string& database);
int Query(const std::string& database, const std::string& sql, bool csv);

}  // namespace studyrun::cli
