#pragma once
// studyrun report DB [--out DIR]: one self-contained HTML page of a study
// database (DIR/<study>-report.html). The page is drawn by the Python package
// scripts/studyrun_report (Plotly from Debian's python3-plotly); this command
// checks the database the way the other commands do, finds that package
// and runs it, so its refusals and exit codes are the engine's.
#include <string>

namespace studyrun::cli {

struct ReportArguments {
  std::string database;
  std::string out_dir = ".";
};

/// The folder holding scripts/report: $STUDYRUN_SCRIPTS_DIR, the installed
/// share/studyrun/scripts beside the binary, or the source tree it was built
/// from; "" when none holds it.
std::string ReportScriptsDir();

int Report(const ReportArguments& args);

}  // namespace studyrun::cli
