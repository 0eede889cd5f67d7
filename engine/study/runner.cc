#include "engine/study/runner.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>

#include "engine/store/result_store.h"
#include "engine/study/evaluate_case.h"

namespace studyrun::study {

namespace {

using Clock = std::chrono::steady_clock;

// Cases per work item: analytic cases take microseconds, so they go in chunks
// (one hand-off to the result buffer per chunk); transient cases take long
// enough to be scheduled one by one.
constexpr size_t kAnalyticChunk = 32;

// The bounded buffer between the workers and the database. Workers append
// finished results; the worker that fills a batch (or finds it due by time)
// takes the one database connection and commits it while the others go on
// computing. Only one thread writes at a time (single writer); a worker that
// finds the buffer at capacity waits for the write in progress, so memory stays
// bounded however many cases a study has. There is no dedicated writer thread:
// on 2 cores one would oversubscribe them (measured: its commits took 1.5x
// longer in wall time), whereas here N jobs means N busy threads.
class ResultBuffer {
 public:
  ResultBuffer(store::ResultStore& db, int64_t run_id, const RunOptions& options, const Plan& plan,
               const store::RegisteredPlan& registered)
      : db_(db),
        run_id_(run_id),
        options_(options),
        plan_(plan),
        registered_(registered),
        total_(registered.pending.size()),
        last_commit_(Clock::now()) {}

  /// Inserts the new case rows; whichever thread writes first does it, so it
  /// overlaps with the other workers' computing and precedes every result.
  void InsertCases() {
    std::lock_guard<std::mutex> writer(write_mutex_);
    EnsureCasesInserted();
  }

  void Add(std::vector<CaseResult>& chunk) {
    bool due, full;
    {
      std::lock_guard<std::mutex> lock(buffer_mutex_);
      for (auto& r : chunk) buffer_.push_back(std::move(r));
      due = buffer_.size() >= options_.batch_size ||
            std::chrono::duration<double>(Clock::now() - last_commit_).count() >= options_.batch_seconds;
      full = buffer_.size() >= options_.buffer_capacity;
    }
    chunk.clear();
    if (!due) return;
    std::unique_lock<std::mutex> writer(write_mutex_, std::try_to_lock);
    if (!writer.owns_lock()) {
      if (!full) return;  // someone is writing; keep computing
      writer.lock();      // at capacity: wait for the write in progress
    }
    WriteBuffered();
  }

  /// Commits whatever is left (call after the workers are done).
  void Finish() {
    std::lock_guard<std::mutex> writer(write_mutex_);
    WriteBuffered();
  }

  bool failed() const { return write_failed_; }
  std::exception_ptr error() const { return error_; }
  size_t written() const { return written_; }
  size_t failed_cases() const { return failed_cases_; }
  double store_seconds() const { return store_seconds_; }
  double insert_seconds() const { return insert_seconds_; }

 private:
  // Caller holds write_mutex_.
  void EnsureCasesInserted() {
    if (cases_inserted_ || write_failed_) return;
    try {
      const auto t0 = Clock::now();
      db_.InsertNewCases(plan_, registered_, run_id_);
      insert_seconds_ = std::chrono::duration<double>(Clock::now() - t0).count();
      cases_inserted_ = true;
    } catch (...) {
      error_ = std::current_exception();
      write_failed_ = true;
    }
  }

  // Caller holds write_mutex_.
  void WriteBuffered() {
    EnsureCasesInserted();
    if (write_failed_) return;
    batch_.clear();
    {
      std::lock_guard<std::mutex> lock(buffer_mutex_);
      batch_.swap(buffer_);
      last_commit_ = Clock::now();
    }
    if (batch_.empty()) return;
    try {
      const auto t0 = Clock::now();
      db_.Write(batch_, run_id_);
      store_seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
    } catch (...) {
      error_ = std::current_exception();
      write_failed_ = true;
      return;
    }
    written_ += batch_.size();
    for (const auto& r : batch_) failed_cases_ += AnyFailure(r) ? 1 : 0;
    if (options_.progress) options_.progress(written_, total_);
  }

  store::ResultStore& db_;
  int64_t run_id_;
  const RunOptions& options_;
  const Plan& plan_;
  const store::RegisteredPlan& registered_;
  size_t total_;
  std::mutex buffer_mutex_;  // guards buffer_, last_commit_
  std::vector<CaseResult> buffer_;
  Clock::time_point last_commit_;
  std::mutex write_mutex_;   // the one database connection; guards the rest
  std::vector<CaseResult> batch_;
  std::atomic<bool> write_failed_{false};
  std::exception_ptr error_;
  size_t written_ = 0, failed_cases_ = 0;
  double store_seconds_ = 0, insert_seconds_ = 0;
  bool cases_inserted_ = false;
};

CaseResult Evaluate(const Plan& plan, const store::PendingCase& pending) {
  CaseResult result;
  try {
    result = EvaluateCase(plan.study(), plan.Case(pending.plan_index));
  } catch (const std::exception& e) {
    result.failed = true;
    result.error = e.what();
  } catch (...) {
    result.failed = true;
    result.error = "unknown error";
  }
  result.case_id = pending.case_id;
  result.seen_before = pending.seen_before;
  return result;
}

}  // namespace

RunSummary RunStudy(const Plan& plan, const RunOptions& options) {
  const auto start = Clock::now();
  store::ResultStore db(options.database);
  const int64_t run_id = db.BeginRun(plan.study(), options.jobs);
  const store::RegisteredPlan registered = db.MatchPlan(plan, options.jobs);
  const double match_s = std::chrono::duration<double>(Clock::now() - start).count();

  const auto& pending = registered.pending;
  ResultBuffer buffer(db, run_id, options, plan, registered);
  const size_t chunk = plan.study().transient ? 1 : kAnalyticChunk;
  const auto chunks = static_cast<long>((pending.size() + chunk - 1) / chunk);
#pragma omp parallel num_threads(std::max(1, options.jobs))
  {
#pragma omp single nowait
    buffer.InsertCases();
#pragma omp for schedule(dynamic, 1) nowait
    for (long c = 0; c < chunks; ++c) {
      if (buffer.failed()) continue;  // the database refused a write: stop computing
      std::vector<CaseResult> results;
      const size_t begin = static_cast<size_t>(c) * chunk, end = std::min(pending.size(), begin + chunk);
      for (size_t i = begin; i < end; ++i) results.push_back(Evaluate(plan, pending[i]));
      buffer.Add(results);
    }
  }
  buffer.Finish();
  if (buffer.error()) std::rethrow_exception(buffer.error());

  RunSummary summary;
  summary.planned = plan.size();
  summary.skipped = registered.already_done;
  summary.run = buffer.written();
  summary.failed = buffer.failed_cases();
  summary.register_s = match_s + buffer.insert_seconds();
  summary.store_s = buffer.store_seconds();
  db.FinishRun(run_id, summary.run, summary.failed);
  summary.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace studyrun::study
