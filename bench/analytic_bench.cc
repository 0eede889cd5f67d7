// Analytic cases per second: the 7-mode simple shaft of the paper, max 50 Hz.
//   build/bin/studyrun_bench --benchmark_filter=Analytic --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include "engine/analytic/receptance.h"
#include "engine/analytic/whirl_bands.h"
#include "engine/model/modal_rotor.h"

namespace {
studyrun::model::Model SimpleShaft(int modes, double b) {
  studyrun::model::Model m;
  m.rotor.type = studyrun::model::RotorType::kUniformBeam;
  auto& beam = m.rotor.beam;
  beam = {12.04, 0.1778, 0, 7833, 2.068e11, modes, std::vector<double>(static_cast<size_t>(modes), 0.005), b, b};
  m.rotor.radius = 0.0889;
  m.stator = {139, 3.361e6, 216};
  m.contact.clearance = 0.04445;
  m.contact.friction = 0.25;
  return m;
}

void BM_AnalyticCase_SimpleShaft7Modes(benchmark::State& state) {
  const auto m = SimpleShaft(7, 6.02);
  for (auto _ : state) {
    const studyrun::analytic::Receptance s(studyrun::model::MakeModalRotor(m.rotor), m.stator);
    auto w = studyrun::analytic::AnalyzeWhirl(s, m.contact.friction, 50.0);
    benchmark::DoNotOptimize(w);
  }
  state.counters["cases/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AnalyticCase_SimpleShaft7Modes);
}  // namespace

BENCHMARK_MAIN();
