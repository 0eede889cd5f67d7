#pragma once
// Runs a planned study into its database: registers the plan (resume: `done`
// hashes are skipped), evaluates the remaining cases on OpenMP worker threads
// (dynamic schedule), and hands each result to one writer thread that commits
// batches in WAL mode. An exception inside a case never escapes: the case is
// recorded `failed` with its message.
#include <functional>
#include <string>

#include "engine/study/plan.h"

namespace studyrun::study {

struct RunOptions {
  std::string database;
  int jobs = 1;
  /// Called from the writer thread after each committed batch (done, total).
  std::function<void(size_t done, size_t total)> progress;
  size_t batch_size = 512;     ///< results per transaction
  double batch_seconds = 0.5;  ///< or commit at least this often
  size_t queue_capacity = 4096;
};

struct RunSummary {
  size_t planned = 0;
  size_t skipped = 0;  ///< already done in the database
  size_t run = 0;
  size_t failed = 0;
  double wall_s = 0;
};

RunSummary RunStudy(const Plan& plan, const RunOptions& options);

}  // namespace studyrun::study
