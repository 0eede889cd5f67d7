#include "engine/study/runner.h"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <thread>

#include "engine/store/bounded_queue.h"
#include "engine/store/result_store.h"
#include "engine/study/evaluate_case.h"

namespace studyrun::study {

RunSummary RunStudy(const Plan& plan, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  store::ResultStore db(options.database);
  const int64_t run_id = db.BeginRun(plan.study(), options.jobs);
  const store::RegisteredPlan registered = db.RegisterPlan(plan, run_id);

  RunSummary summary;
  summary.planned = plan.size();
  summary.skipped = registered.already_done;
  const size_t total = registered.pending.size();

  store::BoundedQueue<CaseResult> queue(options.queue_capacity);
  std::exception_ptr writer_error;
  std::atomic<bool> writer_failed{false};
  size_t written = 0, failed = 0;
  std::thread writer([&] {
    try {
      std::vector<CaseResult> batch;
      auto last_commit = std::chrono::steady_clock::now();
      auto flush = [&] {
        if (batch.empty()) return;
        db.Write(batch, run_id);
        written += batch.size();
        for (const auto& r : batch) failed += AnyFailure(r) ? 1 : 0;
        batch.clear();
        last_commit = std::chrono::steady_clock::now();
        if (options.progress) options.progress(written, total);
      };
      for (;;) {
        bool timed_out = false;
        auto item = queue.Pop(std::chrono::milliseconds(100), timed_out);
        if (item) batch.push_back(std::move(*item));
        const double age = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_commit).count();
        if (batch.size() >= options.batch_size || age >= options.batch_seconds) flush();
        if (!item && !timed_out) break;  // closed and drained
      }
      flush();
    } catch (...) {
      writer_error = std::current_exception();
      writer_failed = true;
      // Keep draining so workers never block on a full queue.
      bool timed_out = false;
      while (queue.Pop(std::chrono::milliseconds(100), timed_out) || timed_out) {
      }
    }
  });

  const Study& study = plan.study();
  const auto n = static_cast<long>(total);
#pragma omp parallel for schedule(dynamic, 16) num_threads(options.jobs)
  for (long i = 0; i < n; ++i) {
    if (writer_failed) continue;
    const auto& pending = registered.pending[static_cast<size_t>(i)];
    CaseResult result;
    try {
      result = EvaluateCase(study, plan.Case(pending.plan_index));
    } catch (const std::exception& e) {
      result.failed = true;
      result.error = e.what();
    } catch (...) {
      result.failed = true;
      result.error = "unknown error";
    }
    result.case_id = pending.case_id;
    result.seen_before = pending.seen_before;
    queue.Push(std::move(result));
  }
  queue.Close();
  writer.join();
  if (writer_error) std::rethrow_exception(writer_error);

  summary.run = written;
  summary.failed = failed;
  db.FinishRun(run_id, written, failed);
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace studyrun::study
