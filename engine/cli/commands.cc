#include "engine/cli/commands.h"

#include <omp.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <iostream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/cli/table_printer.h"
#include "engine/store/merge.h"
#include "engine/store/result_reader.h"
#include "engine/store/result_store.h"
#include "engine/store/schema.h"
#include "engine/store/sqlite.h"
#include "engine/study/plan.h"
#include "engine/run/preflight.h"
#include "engine/run/refine.h"
#include "engine/run/runner.h"
#include "engine/run/touch_advice.h"
#include "engine/study/study_reader.h"

namespace studyrun::cli {

namespace {

int ReportInputError(const study::InputError& e) {
  const auto& ds = e.diagnostics();
  for (const auto& d : ds) std::cerr << "error: " << study::Format(d) << "\n";
  std::cerr << fmt::format("{} error{} in the study; nothing was written.\n", ds.size(), ds.size() == 1 ? "" : "s");
  return kExitInvalidInput;
}

std::string Duration(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  if (seconds < 60) return fmt::format("{:.0f}s", seconds);
  if (seconds < 3600) return fmt::format("{:.0f}m{:02.0f}s", std::floor(seconds / 60), std::fmod(seconds, 60));
  return fmt::format("{:.0f}h{:02.0f}m", std::floor(seconds / 3600), std::fmod(seconds / 60, 60));
}

// SIGINT / SIGTERM during a run: the first asks the run to stop (the
// integrator reads the flag every few steps, so within a fraction of a
// second); SA_RESETHAND: a second one kills at once, SA_NODEFER: even while
// the first one's handler is still writing its line.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

// What the first Ctrl-C says (written from the handler: a fixed text).
const char kRunStopMessage[] =
    "\nstudyrun: stopping now: finished cases are kept, unfinished ones run again on resume (again to abort at once)\n";
const char kMergeStopMessage[] =
    "\nstudyrun: stopping the merge: OUT is left as it was (again to abort at once, leaving OUT.merging)\n";
const char* g_stop_message = kRunStopMessage;

void OnStopSignal(int signal_number) {
  g_signal.store(signal_number);
  g_stop.store(true);
  [[maybe_unused]] const auto ignored = write(STDERR_FILENO, g_stop_message, std::strlen(g_stop_message));
}

void InstallStopHandlers(const char* message = kRunStopMessage) {
  g_stop_message = message;
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_NODEFER;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

const char* SignalName(int signal_number) {
  return signal_number == SIGINT ? "SIGINT" : signal_number == SIGTERM ? "SIGTERM" : "a signal";
}

int ReportEnvironmentError(const std::exception& e) {
  std::cerr << "error: " << e.what() << "\n";
  return kExitEnvironment;
}

// Progress line on a terminal: done/total, cases per second, ETA.
// A rate with the digits that matter: 0.0417, 2.41, 318, 45600.
std::string Rate(double rate) { return rate >= 100 ? fmt::format("{:.0f}", rate) : fmt::format("{:.3g}", rate); }

class Progress {
 public:
  /// `runs_per_case`: transient runs each case makes (0 for an analytic study).
  Progress(bool enabled, size_t runs_per_case)
      : enabled_(enabled), runs_per_case_(runs_per_case), start_(std::chrono::steady_clock::now()) {}
  void Update(size_t done, size_t total) {
    if (!enabled_) return;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = t > 0 ? static_cast<double>(done) / t : 0;
    const double eta = rate > 0 ? static_cast<double>(total - done) / rate : NAN;
    // A transient study counts its runs: 16 cases of 26 speeds are 416 runs,
    // and "0 cases/s" said nothing while they ran.
    const std::string count =
        runs_per_case_ > 0 ? fmt::format("{}/{} cases ({}/{} runs)  {} runs/s", done, total, done * runs_per_case_,
                                         total * runs_per_case_, Rate(rate * static_cast<double>(runs_per_case_)))
                           : fmt::format("{}/{} cases  {} cases/s", done, total, Rate(rate));
    std::cerr << fmt::format("\r  {}  ETA {}   ", count, Duration(eta)) << std::flush;
    shown_ = true;
  }
  /// Ends the progress line (once), so that what follows starts on its own line.
  void Finish() {
    if (enabled_ && shown_) std::cerr << "\n";
    shown_ = false;
  }

 private:
  bool enabled_;
  size_t runs_per_case_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
};

// Transient runs each case of a study makes.
size_t RunsPerCase(const study::Study& s) {
  if (!s.transient) return 0;
  return s.transient->speed_profile ? 1 : s.transient->speeds_rpm.size();
}

// Tables show 10 significant digits; CSV the shortest text that reads back
// to the same double (exact export).
std::string Cell(const store::Statement& s, int i, bool csv) {
  switch (s.ColumnKind(i)) {
    case store::Statement::Kind::kNull: return csv ? "" : "NULL";
    case store::Statement::Kind::kReal: return csv ? fmt::format("{}", s.Double(i)) : fmt::format("{:.10g}", s.Double(i));
    default: return s.Text(i);
  }
}

// status and query read an existing database; refuse a missing one up front
// (opening it read-only would otherwise fail less clearly).
// status of a study with cases still to run: what its modal analysis will
// cost, from the study text its latest run stored (the pre-flight's estimate,
// as plan says it). Status only reads: a text it cannot read again adds nothing.
void AnnounceModalCost(const std::string& database) {
  try {
    store::ResultReader reader(database);
    const auto studies = reader.StudiesByLatestRun();
    if (studies.empty()) return;
    const auto stored = reader.LatestStudy(studies.front());
    if (!stored) return;
    const study::Study s = study::ParseStudy(stored->text, stored->file);
    if (!s.modal) return;
    const study::Plan plan(s);
    for (const auto& w : run::Preflight(plan).warnings)
      if (w.rfind("analyses.modal:", 0) == 0) std::cout << "note: " << w << "\n";
  } catch (const std::exception&) {
  }
}

bool RequireDatabase(const std::string& database) {
  if (access(database.c_str(), R_OK) == 0) return true;
  std::cerr << "error: no database " << database << "\n";
  return false;
}

}  // namespace

int MaxJobs() { return std::min(1024, 4 * std::max(1, omp_get_num_procs())); }

std::string ParseJobs(const std::string& text, int& jobs) {
  size_t used = 0;
  long value = -1;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || value < 0)
    return fmt::format("--jobs must be a whole number of worker threads, 1 to {} (0 = one per core), got '{}'", MaxJobs(),
                       text);
  if (value > MaxJobs())
    return fmt::format("--jobs {} is more than {} (4 per core, {} cores here): extra threads only compete for the cores",
                       text, MaxJobs(), omp_get_num_procs());
  jobs = static_cast<int>(value);
  return {};
}

std::string ParseShard(const std::string& text, size_t& index, size_t& count) {
  unsigned long k = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lu/%lu%c", &k, &n, &tail) != 2 || text.find('-') != std::string::npos || k < 1 ||
      n < 1 || k > n || n > 1'000'000)
    return fmt::format("--shard takes K/N with 1 <= K <= N <= 1000000 (shard K of N), got '{}'", text);
  index = k - 1;
  count = n;
  return {};
}

int Run(const RunArguments& args) {
  size_t shard_index = 0, shard_count = 1;
  if (!args.shard.empty()) {
    if (const std::string error = ParseShard(args.shard, shard_index, shard_count); !error.empty()) {
      std::cerr << "error: " << error << "\n";
      return kExitInvalidInput;
    }
  }
  Progress progress(false, 0);
  try {
    const study::Study s = study::ReadStudyFile(args.study_file);
    progress = Progress(!args.quiet && isatty(STDERR_FILENO), RunsPerCase(s));
    const study::Plan plan(s);
    const run::PreflightReport preflight = run::Preflight(plan);
    if (!args.quiet)
      for (const auto& w : preflight.warnings) std::cerr << "warning: " << w << "\n";
    run::RunOptions options;
    // Each shard has its own database: <study>-shard-K-of-N.db by default.
    const std::string database =
        !args.database.empty() ? args.database
        : shard_count > 1      ? fmt::format("{}-shard-{}-of-{}.db", s.name, shard_index + 1, shard_count)
                               : s.name + ".db";
    options.shard_index = shard_index;
    options.shard_count = shard_count;
    options.jobs = args.jobs > 0 ? args.jobs : omp_get_num_procs();
    options.progress = [&](size_t done, size_t total) { progress.Update(done, total); };
    options.stop = &g_stop;
    InstallStopHandlers();
    // One database per study (the contract): another study joins only when asked.
    store::ResultStore sink(database, s.name, args.add_study);
    sink.set_retry_failed(args.retry_failed);
    const run::RunSummary r = run::RunStudy(plan, sink, options);
    progress.Finish();
    // Said even with --quiet: an interrupted run is not a normal end.
    if (r.interrupted)
      std::cerr << fmt::format(
          "interrupted ({}): {} case{} finished by this run and stored{}; {} of {} cases left: run again to resume. "
          "The run's end is recorded (runs.interrupted = 1).\n",
          SignalName(g_signal.load()), r.run, r.run == 1 ? "" : "s",
          r.discarded > 0 ? fmt::format(", {} stopped in flight and discarded", r.discarded) : "",
          r.planned - r.skipped - r.run, r.planned);
    if (!args.quiet)
      std::cerr << fmt::format(
          "{}{}: {} cases planned, {} already done{}, {} run ({} failed){} in {:.2f} s on {} job{}{} "
          "(planning {:.2f} s, storing {:.2f} s) -> {}\n",
          s.name, shard_count > 1 ? fmt::format(" shard {}/{} of {} cases", shard_index + 1, shard_count, plan.size()) : "",
          r.planned, r.skipped - sink.final_failures(),
          sink.final_failures() > 0 ? fmt::format(", {} failed before (final)", sink.final_failures()) : "", r.run, r.failed,
          r.interrupted ? "; interrupted: run again to resume" : "", r.wall_s, options.jobs, options.jobs == 1 ? "" : "s",
          options.jobs > omp_get_num_procs()
              ? fmt::format(" (more than the {} cores here: the threads share them)", omp_get_num_procs())
              : "",
          r.register_s, r.store_s, database);
    store::ResultReader stored(sink.db());  // what the run stored, through its own connection
    if (!args.quiet && s.analytic) {
      // NULL whip must never hide "you looked in the wrong place".
      // Said only where a larger sweep end was tried and found the whip
      // (whip_search = 'beyond_sweep'); a case with no whip at any sweep end
      // says why in whip_search_reason instead.
      const auto [beyond, suggested] = stored.BeyondSweepAdvice(s.name);
      if (beyond > 0)
        std::cerr << fmt::format("note: {} case{} a whip above the analytic sweep (whip_search = 'beyond_sweep' "
                                 "in the analytic view): raise analyses.analytic.max_frequency_hz{}\n",
                                 beyond, beyond == 1 ? " has" : "s have",
                                 suggested > 0 ? fmt::format(" to {:g} Hz (the largest suggested_max_frequency_hz)", suggested)
                                               : "");
    }
    if (!args.quiet && s.transient) {
      // Where a run starts decides what it finds: say so when none reached the stator.
      const auto [runs, contact] = stored.TransientContact(s.name);
      if (runs > 0 && contact == 0) std::cerr << run::NoContactNote(plan, static_cast<size_t>(runs));
      // Several backward orbits at a speed: what a run finds depends on its
      // start, so say how to keep each (unless the start is swept already).
      bool start_swept = false;
      for (const auto& axis : s.setting_axes) start_swept = start_swept || axis.flag != nullptr;
      if (const int64_t several = s.analytic && !start_swept ? stored.SeveralAttractorRuns(s.name) : 0; several > 0)
        std::cerr << fmt::format(
            "note: {} transient run{} at speeds where the analytic model has more than one whirl band below the "
            "rolling precession omega r / C_r, so more than one orbit a run can settle on: sweep the start "
            "(sweep: {{grid: {{analyses.transient.initial.from: [analytic, default]}}}}) to see which start reaches "
            "which\n",
            several, several == 1 ? " is" : "s are");
    }
    if (s.refine && shard_count > 1 && !args.quiet)
      // A shard holds every N-th case of the plan, so its neighbours along an
      // axis are not the plan's, and max_runs is the whole study's budget:
      // shards refine nothing, and a plain run of the merged database does
      // (it finds the plan's cases done and runs only the refinement's).
      std::cerr << fmt::format(
          "refine {}: not in a shard run (a shard does not hold the plan's neighbouring points); merge the shards, "
          "then `studyrun run {} --db MERGED.db` refines the merged study, running only the cases it adds\n",
          s.refine->axis, args.study_file);
    if (s.refine && shard_count == 1 && !r.interrupted) {
      const bool along_speeds = s.refine->axis == "analyses.transient.speeds_rpm";
      const run::RefineSummary f = along_speeds ? run::RefineSpeeds(plan, sink, stored, options.jobs, &g_stop)
                                                : run::RefineAxis(s, sink, stored, options);
      progress.Finish();
      if (!args.quiet)
        std::cerr << fmt::format(
            "refine {}: {} run{} added in {} round{}; {} boundar{} found, {}{}\n", s.refine->axis, f.runs,
            f.runs == 1 ? "" : "s", f.rounds, f.rounds == 1 ? "" : "s", f.boundaries, f.boundaries == 1 ? "y" : "ies",
            f.open == 0 ? fmt::format("each bracketed within {:g}", s.refine->tolerance)
                        : fmt::format("{} still wider than {:g}", f.open, s.refine->tolerance),
            f.budget_exhausted ? fmt::format(" (max_runs = {} spent: raise it and run again to go on)", s.refine->max_runs)
            : f.interrupted    ? fmt::format(" (interrupted{}: run again to go on)",
                                             f.discarded > 0 ? fmt::format(", the {} runs of the round in flight discarded", f.discarded) : "")
                               : "");
      if (f.interrupted) {
        // The refinement is part of this run: its row ends now, interrupted.
        sink.FinishRun(r.run_id, r.run, r.failed, /*interrupted=*/true);
        if (args.quiet)  // else the refine line above says it
          std::cerr << fmt::format("interrupted ({}) while refining: run again to go on.\n", SignalName(g_signal.load()));
        return kExitInterrupted + g_signal.load();
      }
    }
    if (!args.quiet && sink.final_failures() > 0)
      std::cerr << fmt::format("note: {} case{} failed under this same studyrun build and {} not run again "
                               "(the same code would fail the same way; --retry-failed runs them)\n",
                               sink.final_failures(), sink.final_failures() == 1 ? "" : "s",
                               sink.final_failures() == 1 ? "was" : "were");
    if (r.interrupted) return kExitInterrupted + g_signal.load();
    return r.failed + sink.final_failures() > 0 ? kExitFailures : kExitOk;
  } catch (const study::InputError& e) {
    progress.Finish();
    return ReportInputError(e);
  } catch (const store::OtherStudyError& e) {
    progress.Finish();
    std::cerr << "error: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    progress.Finish();
    return ReportEnvironmentError(e);
  }
}

// The natural frequencies of the first case's rotor (the modes its analyses
// keep), so that a user sees at once whether max_frequency_hz covers them.
void PrintNaturalFrequencies(const study::Study& s, const study::Plan& plan) {
  if (plan.size() == 0) return;
  run::FirstCase first;
  try {
    first = run::DescribeFirstCase(plan);
  } catch (const std::invalid_argument& e) {  // the case fails when run, with this reason
    std::cerr << "warning: case 1 will fail: " << e.what() << "\n";
    return;
  }
  std::vector<std::string> hz;
  size_t above = 0;
  const double sweep_hz = first.sweep_hz;
  for (const double f : first.natural_frequencies_hz) {
    hz.push_back(fmt::format("{:.4g}", f));
    if (s.analytic && f > sweep_hz) ++above;
  }
  const size_t modes = first.natural_frequencies_hz.size();
  if (first.two_plane)
    std::cout << fmt::format("natural frequencies of case 1 (two-plane model: anisotropic, tabulated or pedestal supports; "
                             "the {} lowest, at rest): {} Hz\n",
                             modes, fmt::join(hz, ", "));
  else
    std::cout << fmt::format("natural frequencies of case 1 ({} mode{} kept, at rest): {} Hz\n", modes,
                             modes == 1 ? "" : "s", fmt::join(hz, ", "));
  // What each case runs besides the rub analyses (the first line says those).
  std::vector<std::string> analyses;
  if (s.modal)
    analyses.push_back(fmt::format("modal ({} speed{}, {} modes per whirl direction{})", s.modal->speeds_rpm.size(),
                                   s.modal->speeds_rpm.size() == 1 ? "" : "s", s.modal->modes, s.modal->shapes ? ", shapes" : ""));
  if (s.unbalance)
    analyses.push_back(fmt::format("unbalance ({} speed{} x {} probe{})", s.unbalance->speeds_rpm.size(),
                                   s.unbalance->speeds_rpm.size() == 1 ? "" : "s", s.unbalance->probes.size(),
                                   s.unbalance->probes.size() == 1 ? "" : "s"));
  if (s.statics && s.statics->gravity) analyses.push_back("static (gravity)");
  if (!analyses.empty()) std::cout << fmt::format("each case also runs: {}\n", fmt::join(analyses, ", "));
  if (s.analytic && !(s.analytic->max_frequency_hz > 0))
    std::cout << fmt::format("analytic sweep of case 1 to {:.4g} Hz (derived: analyses.analytic.max_frequency_hz not given)\n",
                             sweep_hz);
  if (above > 0)
    std::cout << fmt::format("note: {} of them lie above analyses.analytic.max_frequency_hz = {:g} Hz (no band is looked for there)\n",
                             above, sweep_hz);
}

namespace {

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\')
      out += std::string("\\") + c;
    else if (static_cast<unsigned char>(c) < 0x20)
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
    else
      out += c;
  }
  return out + "\"";
}

// plan --format json: the same facts for scripts, one object.
void PrintPlanJson(const study::Study& s, const study::Plan& plan, const std::vector<std::string>& plan_warnings, int rows) {
  const size_t runs = !s.transient ? 0 : s.transient->speed_profile ? plan.size() : plan.size() * s.transient->speeds_rpm.size();
  std::vector<std::string> warnings, columns, cases, frequencies, analyses;
  if (s.analytic) analyses.push_back("\"analytic\"");
  if (s.transient) analyses.push_back("\"transient\"");
  if (s.modal) analyses.push_back("\"modal\"");
  if (s.unbalance) analyses.push_back("\"unbalance\"");
  if (s.statics) analyses.push_back("\"static\"");
  for (const auto& w : plan_warnings) warnings.push_back(JsonString(w));
  for (const study::SweepAxis* axis : plan.swept()) columns.push_back(JsonString(model::ColumnName(axis->path)));
  for (size_t i = 0; i < plan.size() && static_cast<int>(i) < rows; ++i) {
    const auto values = plan.Case(i);
    std::vector<std::string> swept;
    for (const study::SweepAxis* axis : plan.swept())
      swept.push_back(JsonString(model::ColumnName(axis->path)) + ": " + JsonString(model::DisplayText(axis->ValueIn(values))));
    cases.push_back(fmt::format("{{\"case\": {}, \"hash\": {}, \"values\": {{{}}}}}", i + 1, JsonString(plan.Hash(values)),
                                fmt::join(swept, ", ")));
  }
  if (plan.size() > 0)
    for (const double f : run::DescribeFirstCase(plan).natural_frequencies_hz) frequencies.push_back(fmt::format("{}", f));
  std::cout << fmt::format(
      "{{\"study\": {}, \"database\": {}, \"cases\": {}, \"transient_runs\": {}, \"analyses\": [{}], "
      "\"natural_frequencies_hz\": [{}], \"swept_columns\": [{}], \"warnings\": [{}], \"first_cases\": [{}]}}\n",
      JsonString(s.name), JsonString(s.name + ".db"), plan.size(), runs,
      fmt::join(analyses, ", "),
      fmt::join(frequencies, ", "), fmt::join(columns, ", "), fmt::join(warnings, ", "), fmt::join(cases, ", "));
}

}  // namespace

int PlanCommand(const std::string& study_file, int rows, bool json) {
  try {
    const study::Study s = study::ReadStudyFile(study_file);
    const study::Plan plan(s);
    const run::PreflightReport preflight = run::Preflight(plan);
    if (json) {
      PrintPlanJson(s, plan, preflight.warnings, rows);
      return kExitOk;
    }
    for (const auto& w : preflight.warnings) std::cerr << "warning: " << w << "\n";
    std::cout << fmt::format("study {}: {} case{}", s.name, plan.size(), plan.size() == 1 ? "" : "s");
    if (s.analytic)
      std::cout << (s.analytic->max_frequency_hz > 0 ? fmt::format(", analytic to {:g} Hz", s.analytic->max_frequency_hz)
                                                     : std::string(", analytic to a derived frequency per case"));
    if (s.transient && s.transient->speed_profile)
      std::cout << fmt::format(", transient: 1 run per case from {:g} to {:g} rpm over {:g} s ({} run{})",
                               s.transient->speed_profile->from_rpm, s.transient->speed_profile->to_rpm,
                               s.transient->duration_s, plan.size(), plan.size() == 1 ? "" : "s");
    else if (s.transient)
      std::cout << fmt::format(", transient at {} speed{} x {:g} s ({} runs)", s.transient->speeds_rpm.size(),
                               s.transient->speeds_rpm.size() == 1 ? "" : "s", s.transient->duration_s,
                               plan.size() * s.transient->speeds_rpm.size());
    std::cout << fmt::format(" -> {}.db (the default --db: named after study:, not after the file)\n", s.name);
    PrintNaturalFrequencies(s, plan);
    std::vector<std::string> header = {"case", "hash"};
    for (const study::SweepAxis* axis : plan.swept()) header.push_back(model::ColumnName(axis->path));
    std::vector<std::vector<std::string>> table;
    for (size_t i = 0; i < plan.size() && static_cast<int>(i) < rows; ++i) {
      const auto values = plan.Case(i);
      std::vector<std::string> row = {std::to_string(i + 1), plan.Hash(values).substr(0, 12)};
      for (const study::SweepAxis* axis : plan.swept()) {
        const auto value = axis->ValueIn(values);
        // A swept start shows its word (stored as 1 = analytic, 0 = default).
        if (axis->IsSetting() && s.setting_axes[static_cast<size_t>(axis->setting)].flag)
          row.push_back(std::get<double>(value) != 0 ? "analytic" : "default");
        else
          row.push_back(model::DisplayText(value));
      }
      table.push_back(row);
    }
    PrintTable(std::cout, header, table, false);
    if (plan.size() > static_cast<size_t>(rows)) std::cout << fmt::format("... {} more\n", plan.size() - rows);
    return kExitOk;
  } catch (const study::InputError& e) {
    return ReportInputError(e);
  }
}

int Status(const std::vector<std::string>& databases) {
  // One database: its counts. Several (the shards of a study): a line each, then the total.
  try {
    store::StatusCounts total;
    std::vector<std::vector<std::string>> rows;
    for (const auto& database : databases) {
      if (!RequireDatabase(database)) return kExitInvalidInput;
      const auto c = store::ReadStatus(database);
      total.done += c.done;
      total.failed += c.failed;
      total.pending += c.pending;
      total.superseded += c.superseded;
      rows.push_back({database, std::to_string(c.done), std::to_string(c.failed), std::to_string(c.pending)});
    }
    if (databases.size() == 1) {
      // The current plan's counts (the views show it), the history, and each run.
      std::cout << fmt::format("done {}\nfailed {}\npending {}\n", total.done, total.failed, total.pending);
      std::cout << fmt::format("database {}\n", databases.front());
      if (total.superseded > 0)
        std::cout << fmt::format("superseded {} (cases of earlier plans only: all_cases and the other all_* views)\n",
                                 total.superseded);
      // sweep.refine: how the boundaries stand (the regime_boundaries view has them).
      if (const auto f = store::ResultReader(databases.front()).Refinement())
        std::cout << fmt::format("refined {} boundaries with {} added runs: {} within tolerance, {} wider{}\n", f->boundaries,
                                 f->added, f->boundaries - f->open, f->open,
                                 f->exhausted > 0 ? fmt::format(" (the budget max_runs ran out in {} case{})", f->exhausted,
                                                                f->exhausted == 1 ? "" : "s")
                                                  : "");
      // A merge of some shards only: its counts are those of the shards it holds.
      for (const auto& gap : store::ReadShardGaps(databases.front())) {
        std::vector<std::string> missing;
        for (const auto& [lo, hi] : store::CompressIds(gap.missing))
          missing.push_back(lo == hi ? std::to_string(lo) : fmt::format("{}-{}", lo, hi));
        std::cout << fmt::format("shards {} of {} of study {} are here, {} missing ({}): the counts above leave out "
                                 "the cases of the missing shards; studyrun merge them in\n",
                                 gap.present.size(), gap.shard_count, gap.study, gap.missing.size(), fmt::join(missing, ", "));
      }
      if (total.pending > 0) AnnounceModalCost(databases.front());
      const auto runs = store::ReadRuns(databases.front());
      bool copied = false;
      for (const auto& r : runs) copied = copied || r.copied_while_running;
      if (runs.size() > 1 || copied) {
        std::vector<std::vector<std::string>> table;
        for (const auto& r : runs)
          table.push_back({std::to_string(r.run_id), r.study, r.started_at, r.current ? "current" : "superseded",
                           std::to_string(r.planned), r.finished ? std::to_string(r.run) : "?", std::to_string(r.failed),
                           r.interrupted            ? "yes"
                           : r.copied_while_running ? "copied while running"
                           : !r.finished            ? "no end recorded"
                                                    : ""});
        std::cout << "\n";
        PrintTable(std::cout, {"run", "study", "started", "plan", "planned", "run", "failed", "interrupted"}, table, false);
        if (copied)
          std::cout << "copied while running: merge copied that shard before it had finished (still running, or "
                       "killed); merge it again once it has finished\n";
      }
    } else {
      rows.push_back({"total", std::to_string(total.done), std::to_string(total.failed), std::to_string(total.pending)});
      PrintTable(std::cout, {"database", "done", "failed", "pending"}, rows, false);
    }
    return total.failed > 0 ? kExitFailures : kExitOk;
  } catch (const std::exception& e) {
    return ReportEnvironmentError(e);
  }
}

int MergeCommand(const std::string& output, const std::vector<std::string>& shards) {
  try {
    InstallStopHandlers(kMergeStopMessage);  // Ctrl-C: OUT as it was, no temporary file left
    const auto m = store::Merge(output, shards, &g_stop);
    std::cerr << fmt::format("merged {} shard database{}: {} cases, {} new -> {}\n", m.inputs, m.inputs == 1 ? "" : "s",
                             m.cases, m.added, output);
    for (const auto& run : m.unfinished)
      std::cerr << fmt::format("note: {} had not finished when it was copied (its shard still running, or killed): its "
                               "cases stored so far are merged, the rest are missing; merge again once it has finished\n",
                               run);
    return kExitOk;
  } catch (const store::MergeRefused& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const store::MergeInterrupted& e) {
    std::cerr << fmt::format("interrupted ({}): {}; merge again to finish\n", SignalName(g_signal.load()), e.what());
    return kExitInterrupted + g_signal.load();
  } catch (const std::exception& e) {
    return ReportEnvironmentError(e);
  }
}

int Query(const std::string& database, const std::string& sql, bool csv) {
  std::unique_ptr<store::ResultReader> reader;
  try {
    if (!RequireDatabase(database)) return kExitInvalidInput;
    reader = std::make_unique<store::ResultReader>(database);  // read-only, refuses a file that is not studyrun's
  } catch (const std::exception& e) {
    return ReportEnvironmentError(e);
  }
  try {
    const auto s = store::PrepareReadOnlyStatement(reader->db(), sql);
    std::vector<std::string> header;
    for (int i = 0; i < s->ColumnCount(); ++i) header.push_back(s->ColumnName(i));
    TableStream table(std::cout, header, csv);
    while (s->Step()) {
      std::vector<std::string> row;
      for (int i = 0; i < s->ColumnCount(); ++i) row.push_back(Cell(*s, i, csv));
      table.Add(std::move(row));
    }
    table.Finish();
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInvalidInput;
  }
}

}  // namespace studyrun::cli
