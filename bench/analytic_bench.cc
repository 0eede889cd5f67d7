// Analytic cases per second: the 7-mode simple shaft of the paper, max 50 Hz.
//   build/bin/studyrun_bench --benchmark_filter=Analytic --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include "engine/analytic/receptance.h"
#include "engine/analytic/whirl_bands.h"
#include "engine/model/modal_rotor.h"
#include "engine/model/paper_models.h"

namespace {
using studyrun::model::PaperSimpleShaft;

void BM_AnalyticCase_SimpleShaft7Modes(benchmark::State& state) {
  const auto m = PaperSimpleShaft(7, 6.02);
  for (auto _ : state) {
    const studyrun::analytic::Receptance s(studyrun::model::MakeModalRotor(m.rotor), m.stator);
    auto w = studyrun::analytic::AnalyzeWhirl(s, m.contact.friction, 50.0);
    benchmark::DoNotOptimize(w);
  }
  state.counters["cases/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AnalyticCase_SimpleShaft7Modes);
}  // namespace
