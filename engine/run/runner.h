#pragma once
// Runs a planned study into a results sink (the study database). The plan is streamed: slices of it
// are hashed and registered (resume: `done` hashes are skipped) by whichever
// worker finds the queue of registered cases running low, while the others
// compute; results are committed in batches through the one database
// connection (single writer, WAL mode). Memory stays flat whatever the size of
// the plan. An exception inside a case never escapes: the case is recorded
// `failed` with its message.
#include <atomic>
#include <functional>
#include <string>

#include "engine/results/result_sink.h"
#include "engine/study/plan.h"

namespace studyrun::run {

struct RunOptions {
  int jobs = 1;
  /// Called after each committed batch (cases run, cases to run), from the
  /// writing thread. The second number shrinks as registration finds cases
  /// that are already done.
  std::function<void(size_t done, size_t total)> progress;
  size_t batch_size = 4096;         ///< results per transaction
  double batch_seconds = 0.5;      ///< or commit at least this often
  size_t buffer_capacity = 32768;  ///< results buffered at most before workers wait for the writer
  /// Or commit once the buffer holds this many database rows (long friction
  /// curves and series), and wait at four times it: memory stays bounded.
  size_t batch_rows = 100'000;
  /// Plan cases hashed and registered per transaction: large, because every
  /// transaction rewrites the pages of the (random) hash index it touches.
  size_t register_slice = 65536;
  /// Run only shard `shard_index` of `shard_count`: the cases whose plan
  /// index is shard_index mod shard_count (interleaved, so that the costly
  /// corners of a grid spread over the shards).
  size_t shard_index = 0, shard_count = 1;
  /// When set (by a signal), no new case starts; a transient case in flight
  /// stops within a few integration steps and is discarded (it reruns on
  /// resume), the finished ones are stored, and the run ends as interrupted.
  const std::atomic<bool>* stop = nullptr;
};

struct RunSummary {
  int64_t run_id = 0;  ///< its row in the sink's runs (FinishRun again to record a later end)
  size_t planned = 0;  ///< cases of the plan (of the shard, when sharded)
  size_t skipped = 0;  ///< already done in the database
  size_t run = 0;
  size_t failed = 0;
  size_t discarded = 0;  ///< cases a signal stopped in flight: not stored, they run on resume
  bool interrupted = false;
  double wall_s = 0;
  double register_s = 0;  ///< hashing the plan and matching it with the database
  double store_s = 0;     ///< time inside result transactions
};

/// Runs the plan's cases into `sink` (the runner knows no database).
RunSummary RunStudy(const study::Plan& plan, results::ResultSink& sink, const RunOptions& options);

}  // namespace studyrun::run
