#pragma once
// Joins shard databases (`studyrun run --shard K/N`) into one database, as if
// one machine had run the study: case ids renumbered in registration order
// (plan order, then each refinement round's new cases in its plan order),
// every table of the schema carried over (or rebuilt, for the registries and
// the plan's ranges), every shard's run rows kept. A case is identified by its
// content hash within its study: one already present is kept once, so merging
// again as late shards finish, or the same shard twice, changes nothing.
//
// OUT is locked first (one merge or run at a time; a second one is refused
// before it touches anything). The merged database is built in OUT.merging;
// a new OUT is that file renamed, an existing OUT is overwritten through
// SQLite in one transaction (the backup API), so a reader holding OUT (and its
// -wal/-shm) sees the old content or the new, never a mix. An interrupted or
// failed merge leaves OUT as it was and removes its temporary file.
#include <stdexcept>
#include <string>
#include <vector>

namespace studyrun::store {

/// An input the merge will not take (another study text or model version,
/// not a studyrun database, a name that is no file): refused before anything
/// is written.
class MergeRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MergeSummary {
  size_t inputs = 0;
  size_t cases = 0;  ///< in the output
  size_t added = 0;  ///< new to the output
  /// One line per run copied before it had finished (its shard still running,
  /// or killed): the output marks it so (runs.interrupted = 2) until a later
  /// merge copies its end.
  std::vector<std::string> unfinished;
};

/// runs.interrupted of a run that merge copied before it had finished.
inline constexpr int kCopiedWhileRunning = 2;

MergeSummary Merge(const std::string& output, const std::vector<std::string>& shards);

}  // namespace studyrun::store
