#pragma once
// Runs another program without a shell: its arguments go to execvp as they
// are, so nothing in them (a path, a job id, sbatch's own output) is ever
// parsed as shell text.
#include <string>
#include <vector>

namespace studyrun::cli {

struct ProgramResult {
  bool started = false;  ///< false: not found on PATH or not executable (spawn_error says why)
  int spawn_error = 0;   ///< errno of the failed start
  int exit_code = -1;    ///< its exit status; -1 when a signal ended it
  std::string output;    ///< its standard output (standard error goes to ours)
};

/// Runs argv[0] (looked up on PATH) with these arguments and waits for it.
ProgramResult RunProgram(const std::vector<std::string>& argv);

/// The text with control characters shown as \n, \t, \xHH: one printable line.
std::string Printable(const std::string& text);

}  // namespace studyrun::cli
