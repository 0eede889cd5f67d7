// The finite-element rotor: reduction of a 100-element rotor to 10 modes
// (target <= 2 ms), and a transient on an FE rotor reduced to 7 modes beside
// the uniform-beam transient with 7 modes (target: within 20 %), both the
// paper's simple shaft at mid-span, 10 s simulated at 360 rpm (whip).
//   build/bin/studyrun_bench --benchmark_filter='Fe|Transient.*7Modes' --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include "engine/model/fe_rotor.h"
#include "engine/model/modal_rotor.h"
#include "engine/model/paper_models.h"
#include "engine/transient/simulate.h"

namespace {

using studyrun::model::BeamTheory;

void BM_FeReduction100Elements10Modes(benchmark::State& state) {
  auto m = studyrun::model::PaperSimpleShaftFe(10, 6.02, 100, BeamTheory::kTimoshenko);
  m.rotor.As<studyrun::model::FiniteElementRotor>()->disks = {{3.0, 300, 20, 10}};
  for (auto _ : state) {
    auto r = studyrun::model::MakeModalRotor(m.rotor);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_FeReduction100Elements10Modes)->Unit(benchmark::kMillisecond);

void RunWhip(benchmark::State& state, const studyrun::model::Model& base) {
  auto m = base;
  m.contact.stiffness = 1e9;
  studyrun::transient::TransientConfig config;
  config.duration_s = 10;
  config.initial_eccentricity = 1.0005;
  config.initial_precession_hz = -5;
  for (auto _ : state) {
    auto r = studyrun::transient::SimulateRun(m, config, 360);
    if (r.failed) state.SkipWithError(r.error.c_str());
    state.counters["steps"] = static_cast<double>(r.steps);
    benchmark::DoNotOptimize(r);
  }
}

void BM_TransientUniformBeam7Modes(benchmark::State& state) { RunWhip(state, studyrun::model::PaperSimpleShaft(7, 6.02)); }
void BM_TransientFe7Modes(benchmark::State& state) { RunWhip(state, studyrun::model::PaperSimpleShaftFe(7, 6.02, 40)); }
BENCHMARK(BM_TransientUniformBeam7Modes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TransientFe7Modes)->Unit(benchmark::kMillisecond);

}  // namespace
