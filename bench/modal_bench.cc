// The modal analysis of a 45-element two-disk rotor (studies/two-disk-rotor.yaml's
// rotor on a finer mesh) at 61 speeds, 0 to 12000 rpm, with the gyroscopic
// moments: the shift-invert Arnoldi path (target <= 0.6 s on one core) beside
// the dense solve of every eigenvalue it replaces; the argument is the modes
// kept per whirl direction. Critical speeds are refined in both.
//   OMP_NUM_THREADS=1 build/bin/studyrun_bench --benchmark_filter=Modal --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include "engine/analytic/modal_analysis.h"
#include "engine/model/model.h"
#include "engine/model/model.h"

namespace {

using studyrun::analytic::ModalConfig;
using studyrun::model::WhirlSolver;

studyrun::model::Model TwoDiskRotor(int elements) {
  studyrun::model::Model m;
  studyrun::model::FiniteElementRotor fe;
  fe.beam = studyrun::model::BeamTheory::kTimoshenko;
  fe.density = 7810;
  fe.youngs_modulus = 2.11e11;
  fe.shear_modulus = 8.12e10;
  fe.sections = {{0.56, 0.01, 0, elements}};
  fe.disks = {{0.24, 0.8, 6.52e-4, 3.53e-4}, {0.32, 0.8, 6.52e-4, 3.53e-4}};
  fe.bearings = {{0.0, 2.0e6, 40}, {0.56, 2.0e6, 40}};
  fe.modes = 4;
  fe.damping_ratio = {0.01};
  fe.gyroscopic = true;
  fe.contact_location = 0.366;
  fe.imbalance_location = 0.366;
  m.rotor.kind = fe;
  m.rotor.radius = 0.005;
  return m;
}

void RunModal(benchmark::State& state, WhirlSolver solver) {
  const auto m = TwoDiskRotor(45);
  ModalConfig config;
  for (int i = 0; i <= 60; ++i) config.speeds_rpm.push_back(200.0 * i);
  config.modes = static_cast<int>(state.range(0));
  config.solver = solver;
  for (auto _ : state) {
    auto r = studyrun::analytic::EvaluateModal(config, m);
    state.counters["critical_speeds"] = static_cast<double>(r.critical_speeds.size());
    benchmark::DoNotOptimize(r);
  }
}

void BM_Modal45Elements61Speeds(benchmark::State& state) { RunModal(state, WhirlSolver::kAuto); }
void BM_Modal45Elements61SpeedsDense(benchmark::State& state) { RunModal(state, WhirlSolver::kDense); }
BENCHMARK(BM_Modal45Elements61Speeds)->Arg(4)->Arg(16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Modal45Elements61SpeedsDense)->Arg(4)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace
