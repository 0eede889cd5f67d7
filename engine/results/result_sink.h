#pragma once
// Where a run puts its results: the runner talks to this interface only (the
// SQLite store implements it; tests use a fake). One sink serves one run, from
// one thread at a time. It only writes: what is read back goes through
// results::StoredResults.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/parameters.h"
#include "engine/results/case_result.h"

namespace studyrun::results {

/// Provenance of one run.
struct RunInfo {
  std::string study, file, text;
  int jobs = 1;
  size_t cases_planned = 0;
  size_t shard_index = 0, shard_count = 1;  ///< which shard of the plan the run holds (0 of 1: all)
  std::vector<std::string> axis_paths;       ///< the sweep axes below `model` ("rotor.disks[0].mass")
  /// Swept analysis settings ("transient.initial.eccentricity"), in the order
  /// of their values in model::CaseValues::settings.
  std::vector<std::string> setting_paths;
};

/// A case of the plan as it is registered: its place and its content hash.
struct PlannedCase {
  size_t plan_index;
  std::string hash;
};

/// The values of a planned case, asked for only when it is new.
using CaseValues = std::function<model::CaseValues(size_t plan_index)>;

/// A registered case still to run.
struct PendingCase {
  size_t plan_index;
  int64_t case_id;
  bool seen_before;  ///< stored before (pending or failed): its old partial results go
};

class ResultSink {
 public:
  virtual ~ResultSink() = default;
  /// Records the run (provenance) and returns its id.
  virtual int64_t BeginRun(const RunInfo& run) = 0;
  /// Registers a slice of the plan, in plan order: a case already `done`
  /// counts in `already_done`, the others are appended to `pending` (new ones
  /// with the next case ids).
  virtual void Register(const std::string& study, const std::vector<PlannedCase>& cases, const CaseValues& values_of,
                        int64_t run_id, std::vector<PendingCase>& pending, size_t& already_done) = 0;
  /// Stores a batch. A case whose data cannot be stored is turned into a
  /// failure (`failed`, `error`) and stored as such; a failure of the sink
  /// itself throws.
  virtual void Write(std::vector<CaseResult>& batch, int64_t run_id) = 0;
  /// Ends the run.
  virtual void FinishRun(int64_t run_id, size_t cases_run, size_t cases_failed, bool interrupted) = 0;
};

/// The writes of adaptive refinement (sweep.refine) besides the runs of
/// enlarged plans, which go through the ResultSink half. What refinement reads
/// back is results::StoredResults.
class RefinementSink : public ResultSink {
 public:
  /// Adds transient runs at new speeds to a done case, in one transaction.
  virtual void AddTransientRuns(int64_t case_id, const std::vector<transient::TransientRunResult>& runs) = 0;
  /// Records how a case's refinement ended: its tolerance, the runs it added,
  /// and whether the budget stopped it before every boundary was bracketed.
  virtual void RecordRefinement(int64_t case_id, const std::string& axis, double tolerance, size_t runs, bool exhausted) = 0;
  /// A refinement along a model axis (`axis` = model.<path>): the boundaries
  /// along it become readable (the regime_boundaries view), by the transient
  /// regime at each speed or, when `analytic`, by each case's analytic regime.
  virtual void RecordAxisBoundaries(const std::string& axis, double tolerance, bool exhausted, bool analytic) = 0;
};

}  // namespace studyrun::results
