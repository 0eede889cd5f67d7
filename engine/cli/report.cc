#include "engine/cli/report.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "engine/cli/commands.h"
#include "engine/cli/program.h"
#include "engine/store/result_reader.h"

#ifndef STUDYRUN_SOURCE_SCRIPTS_DIR
#define STUDYRUN_SOURCE_SCRIPTS_DIR ""
#endif

namespace studyrun::cli {
namespace {

bool HoldsReport(const std::filesystem::path& dir) {
  return !dir.empty() && access((dir / "report").c_str(), X_OK) == 0 &&
         std::filesystem::is_directory(dir / "studyrun_report");
}

}  // namespace

std::string ReportScriptsDir() {
  std::error_code ec;
  if (const char* env = std::getenv("STUDYRUN_SCRIPTS_DIR"); env != nullptr && *env != '\0')
    return HoldsReport(env) ? std::string(env) : "";
  // Installed: <prefix>/bin/studyrun and <prefix>/share/studyrun/scripts.
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = self.parent_path().parent_path() / "share" / "studyrun" / "scripts";
    if (HoldsReport(installed)) return installed.string();
  }
  if (HoldsReport(STUDYRUN_SOURCE_SCRIPTS_DIR)) return STUDYRUN_SOURCE_SCRIPTS_DIR;
  return "";
}

int Report(const ReportArguments& args) {
  // The database first, as every command does: missing is invalid input
  // (exit 2), not studyrun's is the environment refusing (exit 3).
  if (access(args.database.c_str(), R_OK) != 0) {
    std::cerr << "error: no database " << args.database << "\n";
    return kExitInvalidInput;
  }
  try {
    store::ResultReader check(args.database);  // read-only; refuses a file that is not studyrun's
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitEnvironment;
  }
  const std::string dir = ReportScriptsDir();
  if (dir.empty()) {
    std::cerr << "error: the report's scripts (scripts/report and scripts/studyrun_report) are not installed beside "
                 "studyrun; set STUDYRUN_SCRIPTS_DIR to the folder that holds them\n";
    return kExitEnvironment;
  }
  const auto r = RunProgram({dir + "/report", args.database, "--out", args.out_dir});
  if (!r.started) {
    std::cerr << fmt::format("error: cannot start {}/report: {} (it needs /usr/bin/python3, scripts/setup)\n", dir,
                             std::strerror(r.spawn_error));
    return kExitEnvironment;
  }
  std::cout << r.output;
  // The script's codes are the engine's (0, 2 invalid input, 3 environment); anything else, a crash included, is 3.
  if (r.exit_code == kExitOk || r.exit_code == kExitInvalidInput || r.exit_code == kExitEnvironment) return r.exit_code;
  std::cerr << "error: the report failed (" << (r.exit_code < 0 ? std::string("killed by a signal")
                                                                 : "exit " + std::to_string(r.exit_code))
            << ")\n";
  return kExitEnvironment;
}

}  // namespace studyrun::cli
