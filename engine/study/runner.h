#pragma once
// Runs a planned study into its database: registers the plan (resume: `done`
// hashes are skipped), evaluates the remaining cases on OpenMP worker threads
// (dynamic schedule) and commits their results in batches through one
// database connection (single writer, WAL mode). An exception inside a case
// never escapes: the case is recorded `failed` with its message.
#include <functional>
#include <string>

#include "engine/study/plan.h"

namespace studyrun::study {

struct RunOptions {
  std::string database;
  int jobs = 1;
  /// Called after each committed batch (done, total), from the writing thread.
  std::function<void(size_t done, size_t total)> progress;
  size_t batch_size = 512;     ///< results per transaction
  double batch_seconds = 0.5;  ///< or commit at least this often
  size_t buffer_capacity = 32768;  ///< results buffered at most before workers wait for the writer
};

struct RunSummary {
  size_t planned = 0;
  size_t skipped = 0;  ///< already done in the database
  size_t run = 0;
  size_t failed = 0;
  double wall_s = 0;
  double register_s = 0;  ///< matching the plan with the database and inserting its new cases
  double store_s = 0;     ///< time inside result transactions
};

RunSummary RunStudy(const Plan& plan, const RunOptions& options);

}  // namespace studyrun::study
