#pragma once
// The results database of a study: provenance, the planned cases with their
// content hashes, and every result. One ResultStore = one writing connection;
// only the writer thread uses it.
#include <memory>
#include <string>
#include <vector>

#include "engine/store/sqlite.h"
#include "engine/study/case_result.h"
#include "engine/study/plan.h"

namespace studyrun::store {

struct PendingCase {
  size_t plan_index;
  int64_t case_id;
  bool seen_before;  ///< the row existed (pending or failed): old partial results must be cleared
};

struct RegisteredPlan {
  std::vector<PendingCase> pending;  ///< cases to run (new, pending or failed before), plan order
  size_t already_done = 0;           ///< cases whose hash is already `done` (skipped)
  std::vector<PendingCase> new_cases;  ///< not yet in the database: rows to insert, ids assigned
  std::vector<std::string> new_hashes; ///< their content hashes
};

struct StatusCounts {
  int64_t done = 0, failed = 0, pending = 0;
};

class ResultStore {
 public:
  explicit ResultStore(const std::string& path);

  /// Records a run (provenance) and returns its id.
  int64_t BeginRun(const study::Study& study, int jobs);
  /// Matches the plan against the database by content hash (read only): a case
  /// already `done` is skipped, the others are listed to run; cases new to the
  /// database get the next ids in plan order.
  RegisteredPlan MatchPlan(const study::Plan& plan, int jobs);
  /// Inserts the new cases' rows (status pending) in one transaction. Runs
  /// before any of their results is written.
  void InsertNewCases(const study::Plan& plan, const RegisteredPlan& registered, int64_t run_id);
  /// Writes a batch of results in one transaction (replacing any earlier
  /// partial results of those cases).
  void Write(const std::vector<study::CaseResult>& batch, int64_t run_id);
  void FinishRun(int64_t run_id, size_t cases_run, size_t cases_failed);

  Database& db() { return db_; }

 private:
  Database db_;
};

/// Counts of case status in a database (read-only).
StatusCounts ReadStatus(const std::string& path);

}  // namespace studyrun::store
