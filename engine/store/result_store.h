#pragma once
// The results database of a study: provenance, the planned cases with their
// content hashes, and every result. One ResultStore = one writing connection,
// used by one thread at a time, and the only writer of its file: it holds an
// exclusive lock on the file for its lifetime, so a second run into the same
// database is refused (StoreError) instead of interleaving with the first.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/model/parameters.h"
#include "engine/results/result_sink.h"
#include "engine/results/sensitivity.h"
#include "engine/store/sqlite.h"

namespace studyrun::store {

/// Case counts of the current plans (done, failed, pending) and of the
/// cases only earlier plans hold (superseded: kept as history, in all_cases).
struct StatusCounts {
  int64_t done = 0, failed = 0, pending = 0, superseded = 0;
};

/// One parameter's Sobol indices of an output, as `studyrun sensitivity` stores them.
struct SensitivityRow {
  std::string parameter;  ///< the sample axis, e.g. model.contact.friction
  results::SensitivityIndex index;
  size_t rows = 0;        ///< base rows used
  size_t dropped = 0;     ///< base rows left out: the output missing at one of their design points
};

class ResultStore final : public results::RefinementSink {
 public:
  /// Locks the file (refusing a second writer), refuses a database that is
  /// not studyrun's, and creates or migrates the schema.
  explicit ResultStore(const std::string& path);
  /// The same for a run of `study`: unless `add_study`, a database that
  /// already holds other studies (and not this one) is refused with
  /// OtherStudyError, after the lock and before anything is written.
  ResultStore(const std::string& path, const std::string& study, bool add_study);
  ~ResultStore() override;

  /// Records a run (provenance) and returns its id.
  int64_t BeginRun(const results::RunInfo& run) override;
  /// Registers a slice of the plan (in plan order) in one transaction that
  /// reads and inserts: a case whose hash is already `done` is counted in
  /// `already_done`; the others are appended to `pending`, new ones inserted
  /// (status pending) with the next case ids, so ids follow plan order.
  void Register(const std::string& study, const std::vector<results::PlannedCase>& cases,
                const results::CaseValues& values_of, int64_t run_id, std::vector<results::PendingCase>& pending,
                size_t& already_done) override;
  /// Writes a batch of results in one transaction (replacing any earlier
  /// partial results of those cases). A case whose results cannot be stored
  /// as given (a NaN where a value is required, ...) is recorded failed with
  /// the reason instead, and `r.failed`/`r.error` say so; the rest of the
  /// batch is stored. A failure of the database itself throws StoreError.
  void Write(std::vector<results::CaseResult>& batch, int64_t run_id) override;
  void FinishRun(int64_t run_id, size_t cases_run, size_t cases_failed, bool interrupted) override;
  void AddTransientRuns(int64_t case_id, const std::vector<transient::TransientRunResult>& runs) override;
  void RecordRefinement(int64_t case_id, const std::string& axis, double tolerance, size_t runs, bool exhausted) override;
  void RecordAxisBoundaries(const std::string& axis, double tolerance, bool exhausted, bool analytic) override;
  /// Replaces the `sensitivity` rows of `output` (view.column) by `rows`, in
  /// one transaction; `speed_rpm`: the speed of a transient output.
  void WriteSensitivity(const std::string& output, const std::vector<SensitivityRow>& rows,
                        std::optional<double> speed_rpm);

  Database& db() { return *db_; }

  /// By default a case that failed under this very engine build (same
  /// version and git revision, same hash) is final: Register skips it (and
  /// counts it in final_failures()). true: such cases run again.
  void set_retry_failed(bool retry) { retry_failed_ = retry; }
  /// Cases Register skipped as final failures.
  size_t final_failures() const { return final_failures_; }

 private:
  struct Statements;
  void WriteCase(const results::CaseResult& r, int64_t run_id);
  void WriteTransientRun(int64_t case_id, const transient::TransientRunResult& t);
  void WriteFailure(const results::CaseResult& r, int64_t run_id);
  void ResetStatements();
  void DeferHashIndex();
  void RestoreHashIndex();

  int lock_fd_ = -1;  // flock on the database file; closed after the connection
  std::unique_ptr<Database> db_;
  std::unique_ptr<Statements> statements_;
  // Registration state: the study's rows stored before this run, how many of
  // them the plan has matched so far, and how far their case-id scan went.
  bool study_checked_ = false;
  int64_t study_rows_ = 0, matched_ = 0, scanned_case_id_ = 0;
  bool retry_failed_ = false;
  bool hash_index_deferred_ = false;  // dropped for this run's registration, built by FinishRun
  std::string study_hash_;  // of the running study's text: the plan its cases join
  std::vector<std::string> setting_columns_;  // swept settings' columns, in the order of their values
  size_t final_failures_ = 0;
};

/// Takes the exclusive writer's lock on a database file (creating the file
/// if needed) and returns its descriptor; close it to release. StoreError
/// "another studyrun run is writing this database" when it is held.
int LockDatabaseFile(const std::string& path);

/// A run of one study into a database that holds others (one database is one
/// study unless --add-study).
class OtherStudyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Counts of case status in a database (read-only).
StatusCounts ReadStatus(const std::string& path);

/// One run of a database, for `status`: its plan is current when its study
/// text is that of its study's latest run.
struct RunStatus {
  int64_t run_id = 0;
  std::string study, started_at;
  bool current = false;
  int64_t planned = 0, run = 0, failed = 0;
  bool interrupted = false;
  bool finished = true;             ///< its end is recorded (finished_at)
  bool copied_while_running = false;  ///< merge copied it before it had finished (runs.interrupted = 2)
};
std::vector<RunStatus> ReadRuns(const std::string& path);

/// A study whose current plan this database holds only some shards of: its
/// runs of that plan are shards K of N, and no run ran the whole plan.
struct ShardGap {
  std::string study;
  int64_t shard_count = 0;
  std::vector<int64_t> present, missing;  ///< shard numbers K (1-based)
};
std::vector<ShardGap> ReadShardGaps(const std::string& path);

}  // namespace studyrun::store
