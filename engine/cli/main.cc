// studyrun: dry-friction whirl and whip parameter studies. main() only parses
// the command line; the work is in commands.cc and the engine library.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "engine/cli/commands.h"
#include "engine/study/diagnostics.h"
#include "engine/common/version.h"

namespace {
constexpr const char* kDescription = R"(studyrun predicts dry-friction backward whirl and whip between a rotor and a
stator (Childs & Bhattacharya 2007, extending Black 1968) over a design space.
A study file (YAML) names a base rotor/stator/contact model, the analyses to
run and sweeps over any model parameter; results go to SQLite, read with SQL.)";

constexpr const char* kExamples = R"EX(
Examples:
  studyrun plan studies/childs2007-simple-shaft.yaml      # check a study, list its cases
  studyrun run studies/childs2007-simple-shaft.yaml       # -> childs2007-simple-shaft.db
  studyrun run study.yaml --db results.db --jobs 2        # rerun = resume, done cases skipped
  studyrun status results.db                              # done / failed / pending
  studyrun query results.db "SELECT c.rotor_modes, c.rotor_contact_location, w.whip_hz, w.onset_rpm
                             FROM whip w JOIN cases c USING (case_id)"
  studyrun query results.db "SELECT * FROM whirl_ranges" --csv > bands.csv

Views: cases, whirl_ranges, whip, analytic, friction_curve, synchronous_rub,
transient, series, precession_track, whirl_whip_map.

Exit status:
  0    all cases done
  1    the study finished, some cases failed (each recorded with its reason)
  2    invalid input: the study file, an option or the SQL (nothing written)
  3    the environment refused: the database is not studyrun's, another run is
       writing it, the disk is full or read-only, ... (the message names the file)
  130  interrupted by Ctrl-C (143: SIGTERM) after storing the cases in flight;
       run again to resume)EX";

const std::vector<std::string> kCommands = {"run", "plan", "status", "query"};
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "studyrun"};
  app.footer(kExamples);
  app.set_version_flag("--version", std::string("studyrun ") + studyrun::EngineVersion() + " (" +
                                        studyrun::GitRevision() + ", " + studyrun::kModelVersion + ")");
  app.require_subcommand(1);

  // An unknown command gets its own message (CLI11 would only say that a
  // subcommand is required).
  if (argc > 1 && argv[1][0] != '-' &&
      std::find(kCommands.begin(), kCommands.end(), std::string(argv[1])) == kCommands.end()) {
    const std::string near = studyrun::study::NearestWord(argv[1], kCommands);
    std::cerr << "error: unknown command '" << argv[1] << "'"
              << (near.empty() ? "" : " (did you mean '" + near + "'?)") << "; commands: run, plan, status, query"
              << " (studyrun --help)\n";
    return studyrun::cli::kExitInvalidInput;
  }

  studyrun::cli::RunArguments run_args;
  std::string jobs_text;
  auto* run = app.add_subcommand("run", "Run a study into its database (resumes: done cases are skipped)");
  run->add_option("STUDY", run_args.study_file, "study file (YAML)")->required()->check(CLI::ExistingFile);
  run->add_option("--db", run_args.database, "results database (default: <study>.db in the current directory)");
  run->add_option("--jobs,-j", jobs_text,
                  "worker threads, 1 to 4 per core (default: one per core); results do not depend on it");
  run->add_flag("--quiet,-q", run_args.quiet, "no progress or summary");

  std::string plan_file;
  int plan_rows = 10;
  auto* plan = app.add_subcommand("plan", "Validate a study, print its case count and first cases; writes nothing");
  plan->add_option("STUDY", plan_file, "study file (YAML)")->required()->check(CLI::ExistingFile);
  plan->add_option("--rows", plan_rows, "cases to list (default 10)")->check(CLI::NonNegativeNumber);

  std::string status_db;
  auto* status = app.add_subcommand("status", "Count done / failed / pending cases in a database");
  status->add_option("FILE", status_db, "results database")->required();

  std::string query_db, query_sql;
  bool csv = false;
  auto* query = app.add_subcommand("query", "Run read-only SQL on a database and print a table");
  query->add_option("FILE", query_db, "results database")->required();
  query->add_option("SQL", query_sql, "SQL statement (writes are refused)")->required();
  query->add_flag("--csv", csv, "print CSV instead of a table");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : studyrun::cli::kExitInvalidInput;
  }
  if (*run) {
    if (!jobs_text.empty()) {
      if (const std::string error = studyrun::cli::ParseJobs(jobs_text, run_args.jobs); !error.empty()) {
        std::cerr << "error: " << error << "\n";
        return studyrun::cli::kExitInvalidInput;
      }
    }
    return studyrun::cli::Run(run_args);
  }
  if (*plan) return studyrun::cli::PlanCommand(plan_file, plan_rows);
  if (*status) return studyrun::cli::Status(status_db);
  return studyrun::cli::Query(query_db, query_sql, csv);
}
