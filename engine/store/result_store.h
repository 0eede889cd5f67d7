#pragma once
// The results database of a study: provenance, the planned cases with their
// content hashes, and every result. One ResultStore = one writing connection,
// used by one thread at a time, and the only writer of its file: it holds an
// exclusive lock on the file for its lifetime, so a second run into the same
// database is refused (StoreError) instead of interleaving with the first.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/model/parameters.h"
#include "engine/store/sqlite.h"
#include "engine/study/case_result.h"

namespace studyrun::store {

/// Provenance of one `studyrun run`.
struct RunInfo {
  std::string study, file, text;
  int jobs = 1;
  size_t cases_planned = 0;
};

/// A case of the plan, as the store registers it.
struct PlannedCase {
  size_t plan_index;
  std::string hash;  ///< content hash (the case's identity)
};
/// The model parameters of a planned case (one column each), asked for only
/// when the case is new to the database.
using CaseValues = std::function<model::ParameterSet(size_t plan_index)>;

struct PendingCase {
  size_t plan_index;
  int64_t case_id;
  bool seen_before;  ///< the row existed (pending or failed): old partial results must be cleared
};

struct StatusCounts {
  int64_t done = 0, failed = 0, pending = 0;
};

class ResultStore {
 public:
  /// Locks the file (refusing a second writer), refuses a database that is
  /// not studyrun's, and creates or migrates the schema.
  explicit ResultStore(const std::string& path);
  ~ResultStore();

  /// Records a run (provenance) and returns its id.
  int64_t BeginRun(const RunInfo& run);
  /// Registers a slice of the plan (in plan order) in one transaction that
  /// reads and inserts: a case whose hash is already `done` is counted in
  /// `already_done`; the others are appended to `pending`, new ones inserted
  /// (status pending) with the next case ids, so ids follow plan order.
  void Register(const std::string& study, const std::vector<PlannedCase>& cases, const CaseValues& values_of,
                int64_t run_id, std::vector<PendingCase>& pending, size_t& already_done);
  /// Writes a batch of results in one transaction (replacing any earlier
  /// partial results of those cases). A case whose results cannot be stored
  /// as given (a NaN where a value is required, ...) is recorded failed with
  /// the reason instead, and `r.failed`/`r.error` say so; the rest of the
  /// batch is stored. A failure of the database itself throws StoreError.
  void Write(std::vector<study::CaseResult>& batch, int64_t run_id);
  void FinishRun(int64_t run_id, size_t cases_run, size_t cases_failed, bool interrupted);

  Database& db() { return *db_; }

 private:
  struct Statements;
  void WriteCase(const study::CaseResult& r, int64_t run_id);
  void WriteFailure(const study::CaseResult& r, int64_t run_id);
  void ResetStatements();

  int lock_fd_ = -1;  // flock on the database file; closed after the connection
  std::unique_ptr<Database> db_;
  std::unique_ptr<Statements> statements_;
  // Registration state: the study's rows stored before this run, how many of
  // them the plan has matched so far, and how far their case-id scan went.
  bool study_checked_ = false;
  int64_t study_rows_ = 0, matched_ = 0, scanned_case_id_ = 0;
};

/// Counts of case status in a database (read-only).
StatusCounts ReadStatus(const std::string& path);

}  // namespace studyrun::store
