// studyrun: dry-friction whirl and whip parameter studies. main() only parses
// the command line; the work is in commands.cc and the engine library.
#include <iostream>

#include <CLI/CLI.hpp>

#include "engine/cli/commands.h"
#include "engine/version.h"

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
transient, series, whirl_whip_map. Exit status: 0 all cases done, 1 some
failed (each with its reason), 2 invalid input (nothing written).)EX";
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "studyrun"};
  app.footer(kExamples);
  app.set_version_flag("--version", std::string("studyrun ") + studyrun::EngineVersion() + " (" +
                                        studyrun::GitRevision() + ", " + studyrun::kModelVersion + ")");
  app.require_subcommand(1);

  studyrun::cli::RunArguments run_args;
  auto* run = app.add_subcommand("run", "Run a study into its database (resumes: done cases are skipped)");
  run->add_option("STUDY", run_args.study_file, "study file (YAML)")->required()->check(CLI::ExistingFile);
  run->add_option("--db", run_args.database, "results database (default: <study>.db in the current directory)");
  run->add_option("--jobs,-j", run_args.jobs, "worker threads (default: number of cores); results do not depend on it")
      ->check(CLI::NonNegativeNumber);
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
  if (*run) return studyrun::cli::Run(run_args);
  if (*plan) return studyrun::cli::PlanCommand(plan_file, plan_rows);
  if (*status) return studyrun::cli::Status(status_db);
  return studyrun::cli::Query(query_db, query_sql, csv);
}
