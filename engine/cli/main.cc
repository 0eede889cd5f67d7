// studyrun: dry-friction whirl and whip parameter studies. main() only parses
// the command line; the work is in commands.cc and the engine library.
#include <signal.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "engine/cli/commands.h"
#include "engine/cli/report.h"
#include "engine/cli/sensitivity.h"
#include "engine/cli/submit.h"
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
  studyrun run study.yaml --shard 2/4                     # the cases whose plan index is 1 mod 4
  studyrun merge study.db study-shard-*-of-4.db           # one database, as if one machine ran them
  studyrun submit study.yaml --tasks 8 --time 02:00:00    # the same as a Slurm job array + merge job
  studyrun sensitivity study.db --output whip.onset_rpm   # Sobol indices of a sweep.sample saltelli design
  studyrun report study.db --out reports                  # -> reports/<study>-report.html, one page, opens from the file

Views: cases, whirl_ranges, whip, analytic, friction_curve, synchronous_rub,
transient, series, precession_track, whirl_whip_map, rotor_modes, modes
(their columns: README "SQL interface"; units are in the column names).

Exit status:
  0    all cases done
  1    the study finished, some cases failed (each recorded with its reason)
  2    invalid input: the study file, an option or the SQL (nothing written)
  3    the environment refused: the database is not studyrun's, another run is
       writing it, the disk is full or read-only, ... (the message names the file)
  130  interrupted by Ctrl-C (143: SIGTERM): finished cases are stored, a case
       stopped in flight is discarded; run again to resume)EX";

const std::vector<std::string> kCommands = {"run", "plan", "status", "query", "merge", "submit", "sensitivity", "report"};
}  // namespace

int main(int argc, char** argv) {
  // A file size limit (ulimit -f) is then a failed write (EFBIG), reported as
  // a full disk with the file's name, cleaned up, exit 3; SIGXFSZ's default
  // would kill studyrun without a word (a merge's OUT.merging left behind).
  signal(SIGXFSZ, SIG_IGN);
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
              << (near.empty() ? "" : " (did you mean '" + near + "'?)") << "; commands: run, plan, status, query, merge, submit, sensitivity, report"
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
  run->add_flag("--quiet,-q", run_args.quiet, "no progress or summary (an interruption is still reported)");
  run->add_flag("--add-study", run_args.add_study,
                "allow a database that already holds another study (by default one database is one study)");
  run->add_flag("--retry-failed", run_args.retry_failed,
                "run again the cases that failed under this same studyrun build (by default such a failure is final)");
  run->add_option("--shard", run_args.shard,
                  "K/N: only the cases whose plan index is K-1 mod N, into their own database "
                  "(default <study>-shard-K-of-N.db); `studyrun merge` joins the shards. A shard refines nothing "
                  "(sweep.refine): run the study on the merged database to refine it");

  std::string plan_file;
  int plan_rows = 10;
  auto* plan = app.add_subcommand("plan", "Validate a study, print its case count and first cases; writes nothing");
  plan->add_option("STUDY", plan_file, "study file (YAML)")->required()->check(CLI::ExistingFile);
  plan->add_option("--rows", plan_rows, "cases to list (default 10)")->check(CLI::NonNegativeNumber);
  std::string plan_format = "text";
  plan->add_option("--format", plan_format, "text (default) or json (one object, for scripts)")
      ->check(CLI::IsMember({"text", "json"}));

  std::vector<std::string> status_dbs;
  auto* status = app.add_subcommand("status", "Count done / failed / pending cases (a line per database, then the total)");
  status->add_option("FILE", status_dbs, "results database(s), e.g. the shards of a study")->required();

  studyrun::cli::SubmitArguments submit_args;
  auto* submit = app.add_subcommand("submit", "Submit a study to Slurm: a job array of shards and a merge job after them");
  submit->add_option("STUDY", submit_args.study_file, "study file (YAML)")->required()->check(CLI::ExistingFile);
  submit->add_option("--tasks", submit_args.tasks, "number N of shard tasks (array tasks)")->required();
  std::string cpus_text;
  auto* cpus_option =
      submit->add_option("--cpus-per-task", cpus_text, "cores per task, 1 to 1024, its --jobs (default: the cores here)");
  submit->add_option("--partition", submit_args.partition, "Slurm partition (default: the cluster's)");
  submit->add_option("--time", submit_args.time_limit, "time limit per task, as sbatch --time");
  submit->add_option("--dir", submit_args.dir, "job folder: scripts, shards/, logs/, <study>.db (default slurm-<study>)");
  submit->add_flag("--dry-run", submit_args.dry_run, "write and print the scripts, submit nothing");

  std::string merge_out;
  std::vector<std::string> merge_in;
  auto* merge = app.add_subcommand("merge", "Join shard databases into one, as if one machine had run the study");
  merge->add_option("OUT", merge_out, "the merged database (created, or extended: merging again adds late shards)")->required();
  merge->add_option("SHARD", merge_in, "shard databases (studyrun run --shard K/N)")->required();

  std::string query_db, query_sql;
  bool csv = false;
  auto* query = app.add_subcommand("query", "Run read-only SQL on a database and print a table");
  query->add_option("FILE", query_db, "results database")->required();
  query->add_option("SQL", query_sql, "SQL statement (writes are refused)")->required();
  query->add_flag("--csv", csv, "print CSV instead of a table");

  studyrun::cli::SensitivityArguments sensitivity_args;
  double sensitivity_speed = 0;
  auto* sensitivity = app.add_subcommand(
      "sensitivity", "Sobol indices (first order and total, with 95 % intervals) of one output over a Saltelli design");
  sensitivity->add_option("DB", sensitivity_args.database, "results database of a study with sweep.sample method: saltelli")
      ->required();
  sensitivity->add_option("--output", sensitivity_args.output,
                          "the output: a column (whip_hz, onset_rpm, friction_threshold) or VIEW.COLUMN (whip.onset_rpm)")
      ->required();
  sensitivity->add_option("--by", sensitivity_args.by,
                          "the view the column is read from, one with a row per case (default: whip, analytic, then cases)");
  auto* speed_option =
      sensitivity->add_option("--speed", sensitivity_speed, "for a transient column: the speed [rpm] whose runs are read");
  sensitivity->add_option("--study", sensitivity_args.study,
                          "the study whose design is read, in a database holding several (default: the latest run's)");
  sensitivity->footer(
      "Example: studyrun sensitivity whip-onset.db --output whip.onset_rpm\n"
      "Prints a table and writes it to the database's `sensitivity` table (one row per parameter).");

  studyrun::cli::ReportArguments report_args;
  auto* report = app.add_subcommand(
      "report", "Write one self-contained HTML page of a study database (figures, tables; no network, opens from the file)");
  report->add_option("DB", report_args.database, "results database")->required();
  report->add_option("--out", report_args.out_dir, "folder of the page <study>-report.html (default: the current folder)");
  report->footer("Example: studyrun report two-disk-rotor.db --out reports\n"
                 "Needs Debian's python3-plotly and python3-pandas (scripts/setup installs them).");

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
  if (*plan) return studyrun::cli::PlanCommand(plan_file, plan_rows, plan_format == "json");
  if (*status) return studyrun::cli::Status(status_dbs);
  if (*submit) {
    if (*cpus_option) {
      if (const std::string error = studyrun::cli::ParseCpusPerTask(cpus_text, submit_args.cpus_per_task); !error.empty()) {
        std::cerr << "error: " << error << "\n";
        return studyrun::cli::kExitInvalidInput;
      }
    }
    return studyrun::cli::Submit(submit_args);
  }
  if (*merge) return studyrun::cli::MergeCommand(merge_out, merge_in);
  if (*report) return studyrun::cli::Report(report_args);
  if (*sensitivity) {
    if (*speed_option) sensitivity_args.speed_rpm = sensitivity_speed;
    return studyrun::cli::Sensitivity(sensitivity_args);
  }
  return studyrun::cli::Query(query_db, query_sql, csv);
}
