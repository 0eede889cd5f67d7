// Transient runs of the paper's 7-mode simple shaft at mid-span (k_L = 1e9 N/m,
// defaults otherwise), 10 s simulated: a whip (360 rpm) and a whirl (180 rpm).
// Reports wall time per run and simulated seconds per wall second.
//   build/bin/studyrun_bench --benchmark_filter=Transient --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include "engine/transient/simulate.h"
#include "engine/model/paper_models.h"

namespace {

void RunTransient(benchmark::State& state, double speed_rpm) {
  auto m = studyrun::model::PaperSimpleShaft(7, 6.02);
  m.contact.stiffness = 1e9;
  studyrun::transient::TransientConfig config;
  config.duration_s = 10;
  config.initial_eccentricity = 1.0005;
  config.initial_precession_hz = -5;
  long steps = 0;
  for (auto _ : state) {
    auto r = studyrun::transient::SimulateRun(m, config, speed_rpm);
    if (r.failed) state.SkipWithError(r.error.c_str());
    steps = r.steps;
    benchmark::DoNotOptimize(r);
  }
  state.counters["simulated_s_per_wall_s"] =
      benchmark::Counter(config.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["steps"] = static_cast<double>(steps);
}

void BM_TransientWhip360rpm(benchmark::State& state) { RunTransient(state, 360); }
void BM_TransientWhirl180rpm(benchmark::State& state) { RunTransient(state, 180); }
BENCHMARK(BM_TransientWhip360rpm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TransientWhirl180rpm)->Unit(benchmark::kMillisecond);

}  // namespace
