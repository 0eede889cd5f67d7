#include "engine/run/runner.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "engine/run/evaluate_case.h"

namespace studyrun::run {

using results::CaseResult;
using results::PendingCase;
using results::PlannedCase;

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// Cases per work item: analytic cases take microseconds, so they go in chunks
// (one hand-off to the result buffer per chunk); transient cases take long
// enough to be scheduled one by one.
constexpr size_t kAnalyticChunk = 32;

// Database rows a result writes (outcome, bands, curve, synchronous points,
// transient runs with their series and track): what it holds in memory.
size_t RowCount(const CaseResult& r) {
  size_t rows = 1;
  if (r.analytic) rows += r.analytic->whirl.bands.size() + r.analytic->curve.size() + r.analytic->synchronous.size();
  if (r.contact_families) {
    rows += 1 + r.contact_families->receptance.size();
    for (const auto& f : r.contact_families->families) rows += 1 + f.bands.size() + f.curve.size();
  }
  for (const auto& t : r.transient) rows += 1 + t.series.size() + t.track.size();
  return rows;
}

// The one database connection, shared by the workers under a mutex: the
// bounded result buffer and the registration of plan slices both go through
// it. Workers append finished results; the worker that fills a batch (or finds
// it due by time) commits it while the others go on computing. A worker that
// finds the buffer at capacity waits for the write in progress, so memory
// stays bounded. There is no dedicated writer thread: on 2 cores one would
// oversubscribe them (measured: its commits took 1.5x longer in wall time),
// whereas here N jobs means N busy threads.
class Writer {
 public:
  Writer(results::ResultSink& db, int64_t run_id, const RunOptions& options, size_t total)
      : db_(db), run_id_(run_id), options_(options), total_(total), last_commit_(Clock::now()) {
    // The buffer and the batch swap at every commit: room for a batch and the
    // results that arrive while it is written, so neither grows by copying.
    const size_t room = std::min(options.buffer_capacity, 2 * options.batch_size);
    buffer_.reserve(room);
    batch_.reserve(room);
  }

  void Add(std::vector<CaseResult>& chunk) {
    bool due, full;
    {
      std::lock_guard<std::mutex> lock(buffer_mutex_);
      for (auto& r : chunk) {
        buffered_rows_ += RowCount(r);
        buffer_.push_back(std::move(r));
      }
      due = buffer_.size() >= options_.batch_size || buffered_rows_ >= options_.batch_rows ||
            Seconds(last_commit_) >= options_.batch_seconds;
      full = buffer_.size() >= options_.buffer_capacity || buffered_rows_ >= 4 * options_.batch_rows;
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

  /// Registers a slice of the plan; returns false when the database refused.
  bool Register(const std::string& study, const std::vector<PlannedCase>& slice, const results::CaseValues& values_of,
                std::vector<PendingCase>& pending, size_t& already_done) {
    std::lock_guard<std::mutex> writer(write_mutex_);
    if (failed_) return false;
    try {
      const size_t done_before = already_done;
      db_.Register(study, slice, values_of, run_id_, pending, already_done);
      total_ -= already_done - done_before;
      return true;
    } catch (...) {
      Fail();
      return false;
    }
  }

  /// Commits whatever is left (call after the workers are done).
  void Finish() {
    std::lock_guard<std::mutex> writer(write_mutex_);
    WriteBuffered();
  }

  bool failed() const { return failed_; }
  std::exception_ptr error() const { return error_; }
  size_t written() const { return written_; }
  size_t failed_cases() const { return failed_cases_; }
  double store_seconds() const { return store_seconds_; }

 private:
  // Caller holds write_mutex_.
  void Fail() {
    error_ = std::current_exception();
    failed_ = true;
  }

  // Caller holds write_mutex_.
  void WriteBuffered() {
    if (failed_) return;
    batch_.clear();
    {
      std::lock_guard<std::mutex> lock(buffer_mutex_);
      batch_.swap(buffer_);
      buffered_rows_ = 0;
      last_commit_ = Clock::now();
    }
    if (batch_.empty()) return;
    try {
      const auto t0 = Clock::now();
      db_.Write(batch_, run_id_);
      store_seconds_ += Seconds(t0);
    } catch (...) {
      Fail();
      return;
    }
    written_ += batch_.size();
    for (const auto& r : batch_) failed_cases_ += r.Failed() ? 1 : 0;
    if (options_.progress) options_.progress(written_, total_);
  }

  results::ResultSink& db_;
  int64_t run_id_;
  const RunOptions& options_;
  size_t total_;  // cases to run: the plan less those found done so far
  std::mutex buffer_mutex_;  // guards buffer_, buffered_rows_, last_commit_
  std::vector<CaseResult> buffer_;
  size_t buffered_rows_ = 0;
  Clock::time_point last_commit_;
  std::mutex write_mutex_;   // the one database connection; guards the rest
  std::vector<CaseResult> batch_;
  std::atomic<bool> failed_{false};
  std::exception_ptr error_;
  size_t written_ = 0, failed_cases_ = 0;
  double store_seconds_ = 0;
};

// Registered cases waiting for a worker, fed slice by slice from the plan in
// plan order (so new cases get their ids in plan order, whatever the thread
// count). A worker that finds the queue below half a slice registers the next
// slice itself, outside the queue's lock, while the others keep computing;
// workers that find nothing to compute help it hash the slice (a resume of a
// finished study is all hashing).
class WorkQueue {
 public:
  WorkQueue(const study::Plan& plan, Writer& writer, const RunOptions& options)
      : plan_(plan), writer_(writer), options_(options), count_(ShardSize(plan.size(), options)) {}

  /// Cases of the plan in this run's shard.
  static size_t ShardSize(size_t plan_size, const RunOptions& o) {
    return plan_size > o.shard_index ? (plan_size - o.shard_index + o.shard_count - 1) / o.shard_count : 0;
  }

  /// Up to `n` cases to compute, or none when the plan is exhausted (or the
  /// run stops).
  std::vector<PendingCase> Take(size_t n) {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      if (Stopping()) return {};
      const bool low = queue_.size() < std::max<size_t>(1, options_.register_slice / 2);
      if (low && !registering_ && next_ < count_) {
        RegisterNext(lock);
        continue;
      }
      if (!queue_.empty()) {
        std::vector<PendingCase> out;
        while (!queue_.empty() && out.size() < n) {
          out.push_back(queue_.front());
          queue_.pop_front();
        }
        return out;
      }
      if (!registering_) return {};  // everything registered and taken
      if (hashing_ && hashing_->next < hashing_->slice.size()) {
        const auto job = hashing_;
        lock.unlock();
        Hash(*job);
        lock.lock();
        continue;
      }
      registered_.wait(lock);
    }
  }

  size_t already_done() const { return already_done_; }
  double register_seconds() const { return register_seconds_; }

 private:
  bool Stopping() const {
    return writer_.failed() || (options_.stop && options_.stop->load(std::memory_order_relaxed));
  }

  // A slice being hashed, shared out in chunks.
  struct HashJob {
    std::vector<PlannedCase> slice;
    std::atomic<size_t> next{0}, done{0};
  };
  static constexpr size_t kHashChunk = 256;
  static constexpr size_t kFirstSlice = 2048;

  void Hash(HashJob& job) {
    const size_t n = job.slice.size();
    for (size_t k; (k = job.next.fetch_add(kHashChunk)) < n;) {
      const size_t end = std::min(n, k + kHashChunk);
      thread_local model::CaseValues values;
      for (size_t j = k; j < end; ++j) {
        plan_.CaseInto(job.slice[j].plan_index, values);
        job.slice[j].hash = plan_.Hash(values);
      }
      if (job.done.fetch_add(end - k) + (end - k) == n) {
        std::lock_guard<std::mutex> lock(mutex_);
        hashed_.notify_all();
      }
    }
  }

  // Called with the lock held; releases it while hashing and registering.
  void RegisterNext(std::unique_lock<std::mutex>& lock) {
    registering_ = true;
    // The first slices are small, so that computing starts at once; they
    // double up to register_slice, which amortises the index's page writes.
    const size_t slice = std::min(options_.register_slice, kFirstSlice << std::min<size_t>(slices_, 20));
    ++slices_;
    const size_t begin = next_, end = std::min(count_, begin + slice);
    next_ = end;
    const auto t0 = Clock::now();
    auto job = std::make_shared<HashJob>();
    job->slice.resize(end - begin);
    for (size_t m = begin; m < end; ++m)
      job->slice[m - begin].plan_index = options_.shard_index + m * options_.shard_count;
    hashing_ = job;
    registered_.notify_all();  // idle workers: come and help
    lock.unlock();
    Hash(*job);
    lock.lock();
    hashed_.wait(lock, [&] { return job->done == job->slice.size(); });
    hashing_.reset();
    lock.unlock();
    std::vector<PendingCase> pending;
    size_t done = 0;
    writer_.Register(plan_.study().name, job->slice, [&](size_t i) { return plan_.Case(i); }, pending, done);
    const double seconds = Seconds(t0);
    lock.lock();
    for (const auto& p : pending) queue_.push_back(p);
    already_done_ += done;
    register_seconds_ += seconds;
    registering_ = false;
    registered_.notify_all();
  }

  const study::Plan& plan_;
  Writer& writer_;
  const RunOptions& options_;
  std::mutex mutex_;
  std::condition_variable registered_;
  std::condition_variable hashed_;
  std::shared_ptr<HashJob> hashing_;  // the slice being hashed, if any
  std::deque<PendingCase> queue_;
  const size_t count_;  // cases of the shard (of the plan when not sharded)
  size_t next_ = 0;     // first shard position not yet registered
  size_t slices_ = 0;  // slices registered so far
  bool registering_ = false;
  size_t already_done_ = 0;
  double register_seconds_ = 0;
};

CaseResult Evaluate(const study::Plan& plan, const PendingCase& pending, const std::atomic<bool>* stop) {
  CaseResult result;
  try {
    // The plan validated every case when it was built.
    thread_local model::CaseValues values;
    plan.CaseInto(pending.plan_index, values);
    result = EvaluateCase(plan.study(), values, /*validated=*/true, stop);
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

RunSummary RunStudy(const study::Plan& plan, results::ResultSink& db, const RunOptions& options) {
  const auto start = Clock::now();
  if (options.shard_count < 1 || options.shard_index >= options.shard_count)
    throw std::invalid_argument("shard index must be below the shard count");
  const size_t cases = WorkQueue::ShardSize(plan.size(), options);
  std::vector<std::string> axis_paths;
  for (const study::SweepAxis* axis : plan.swept()) axis_paths.push_back(axis->path);
  std::vector<std::string> setting_paths;
  for (const auto& axis : plan.study().setting_axes) setting_paths.push_back(axis.path.substr(std::string("analyses.").size()));
  const int64_t run_id = db.BeginRun({plan.study().name, plan.study().file, plan.study().text, options.jobs, cases,
                                      options.shard_index, options.shard_count, axis_paths, setting_paths});

  Writer writer(db, run_id, options, cases);
  WorkQueue work(plan, writer, options);
  const size_t chunk = plan.study().transient ? 1 : kAnalyticChunk;
  // A case whose transient runs a signal cut short is unfinished: it is
  // dropped, never stored, so the database holds only whole cases and a
  // resume runs it again from its start (the same numbers as an
  // uninterrupted run, whatever --jobs).
  std::atomic<size_t> discarded{0};
#pragma omp parallel num_threads(std::max(1, options.jobs))
  {
    std::vector<CaseResult> results;
    for (auto taken = work.Take(chunk); !taken.empty(); taken = work.Take(chunk)) {
      for (const auto& c : taken) {
        CaseResult r = Evaluate(plan, c, options.stop);
        if (r.Interrupted())
          ++discarded;
        else
          results.push_back(std::move(r));
      }
      writer.Add(results);
    }
  }
  writer.Finish();
  if (writer.error()) std::rethrow_exception(writer.error());

  RunSummary summary;
  summary.run_id = run_id;
  summary.planned = cases;
  summary.skipped = work.already_done();
  summary.run = writer.written();
  summary.failed = writer.failed_cases();
  summary.discarded = discarded.load();
  // Stopped with cases left: a signal after the last case changes nothing.
  summary.interrupted = options.stop && options.stop->load() && summary.skipped + summary.run < cases;
  summary.register_s = work.register_seconds();
  summary.store_s = writer.store_seconds();
  db.FinishRun(run_id, summary.run, summary.failed, summary.interrupted);
  summary.wall_s = Seconds(start);
  return summary;
}

}  // namespace studyrun::run
