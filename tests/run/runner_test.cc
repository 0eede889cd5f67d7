// The runner on its own, against a fake results sink: what it registers and
// in which order, what it writes, how memory stays bounded, and what happens
// when the sink fails or the run is asked to stop.
#include "engine/run/runner.h"

#include <atomic>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "engine/study/study_reader.h"
#include "tests/test_support.h"

namespace studyrun::run {
namespace {

// Stores everything in memory; can fail on the n-th write, or be slow.
class FakeSink final : public results::ResultSink {
 public:
  int64_t BeginRun(const results::RunInfo& run) override {
    planned = run.cases_planned;
    return 7;
  }
  void Register(const std::string&, const std::vector<results::PlannedCase>& cases, const results::CaseValues& values_of,
                int64_t run_id, std::vector<results::PendingCase>& pending, size_t& already_done) override {
    EXPECT_EQ(run_id, 7);
    ++registrations;
    for (const auto& c : cases) {
      EXPECT_EQ(c.hash.size(), 32u);
      if (done_hashes.count(c.hash)) {
        ++already_done;
        continue;
      }
      EXPECT_FALSE(values_of(c.plan_index).model.empty());
      ids[c.hash] = next_id;
      registered_order.push_back(c.plan_index);
      pending.push_back({c.plan_index, next_id++, false});
    }
  }
  void Write(std::vector<results::CaseResult>& batch, int64_t) override {
    const int n = ++writes;
    if (n == fail_on_write) throw std::runtime_error("disk full (fake)");
    std::lock_guard<std::mutex> lock(mutex);
    largest_batch = std::max(largest_batch, batch.size());
    for (auto& r : batch) written[r.case_id] = r;
    if (slow_writes) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  void FinishRun(int64_t, size_t run, size_t failed, bool was_interrupted) override {
    finished = true;
    cases_run = run;
    cases_failed = failed;
    interrupted = was_interrupted;
  }

  std::set<std::string> done_hashes;
  std::map<std::string, int64_t> ids;
  int64_t next_id = 1;
  std::vector<size_t> registered_order;
  std::map<int64_t, results::CaseResult> written;
  std::mutex mutex;
  size_t planned = 0, largest_batch = 0, cases_run = 0, cases_failed = 0;
  int registrations = 0, fail_on_write = 0;
  std::atomic<int> writes{0};
  bool slow_writes = false, finished = false, interrupted = false;
};

study::Study Analytic(int contact_points) {
  return study::ParseStudy("study: runner\n" + testing::SimpleShaftModelYaml() +
                               "analyses:\n  analytic:\n    max_frequency_hz: 50\nsweep:\n  grid:\n"
                               "    model.rotor.contact_location: {linspace: [0.5, 11.5, " +
                               std::to_string(contact_points) + "]}\n    model.rotor.modes: [1, 7]\n",
                           "runner.yaml");
}

TEST(Runner, RegistersThePlanInOrderInSlicesAndWritesEveryCaseOnce) {
  const study::Study s = Analytic(500);
  const study::Plan plan(s);
  for (int jobs : {1, 2}) {
    FakeSink sink;
    RunOptions options;
    options.jobs = jobs;
    options.register_slice = 128;
    const RunSummary r = RunStudy(plan, sink, options);
    EXPECT_EQ(r.run, 1000u);
    EXPECT_EQ(sink.planned, 1000u);
    EXPECT_EQ(sink.registrations, 8);  // ceil(1000 / 128)
    ASSERT_EQ(sink.registered_order.size(), 1000u);
    for (size_t i = 0; i < 1000; ++i) EXPECT_EQ(sink.registered_order[i], i) << "ids follow plan order";
    EXPECT_EQ(sink.written.size(), 1000u);
    EXPECT_TRUE(sink.finished);
    EXPECT_EQ(sink.cases_run, 1000u);
    EXPECT_FALSE(sink.interrupted);
  }
}

TEST(Runner, SkipsWhatTheSinkKnowsDone) {
  const study::Study s = Analytic(50);
  const study::Plan plan(s);
  FakeSink sink;
  for (size_t i = 0; i < plan.size(); i += 2) sink.done_hashes.insert(plan.Hash(plan.Case(i)));
  const RunSummary r = RunStudy(plan, sink, RunOptions{});
  EXPECT_EQ(r.skipped, 50u);
  EXPECT_EQ(r.run, 50u);
  EXPECT_EQ(sink.written.size(), 50u);
}

TEST(Runner, ABufferAtCapacityMakesWorkersWaitSoBatchesStayBounded) {
  const study::Study s = Analytic(500);
  const study::Plan plan(s);
  FakeSink sink;
  sink.slow_writes = true;  // the writer lags: workers must wait, not pile up results
  RunOptions options;
  options.jobs = 2;
  options.batch_size = 16;
  options.buffer_capacity = 64;
  options.batch_seconds = 1e9;
  const RunSummary r = RunStudy(plan, sink, options);
  EXPECT_EQ(r.run, 1000u);
  EXPECT_LE(sink.largest_batch, 64u + 2 * 32u);  // capacity plus one chunk per worker in flight
}

TEST(Runner, AFailingWriteStopsTheRunAndIsRethrown) {
  const study::Study s = Analytic(500);
  const study::Plan plan(s);
  FakeSink sink;
  sink.fail_on_write = 2;
  RunOptions options;
  options.jobs = 2;
  options.batch_size = 64;
  EXPECT_THROW(RunStudy(plan, sink, options), std::runtime_error);
  EXPECT_LT(sink.written.size(), 1000u);
  EXPECT_FALSE(sink.finished);
}

TEST(Runner, AStopRequestEndsTheRunAsInterruptedAfterStoringWhatRan) {
  const study::Study s = Analytic(500);
  const study::Plan plan(s);
  FakeSink sink;
  std::atomic<bool> stop{true};  // asked to stop before the first case
  RunOptions options;
  options.stop = &stop;
  const RunSummary r = RunStudy(plan, sink, options);
  EXPECT_TRUE(r.interrupted);
  EXPECT_TRUE(sink.finished);
  EXPECT_TRUE(sink.interrupted);
  EXPECT_EQ(r.run, sink.written.size());
  EXPECT_LT(r.run, 1000u);
}

}  // namespace
}  // namespace studyrun::run
