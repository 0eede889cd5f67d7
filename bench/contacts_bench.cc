// A transient with two contacts against one contact on the same rotor (issue
// 22: two contacts cost at most 1.3x one): the paper's 7-mode simple shaft
// (k_L = 1e9 N/m) rubbing at L/4 alone, and at L/4 and 3L/4 with the same
// stator at each, 10 s simulated at 360 rpm (whip in both), the start of the
// Transient benchmarks. Reports wall time per run and per integrator step.
//   build/bin/studyrun_bench --benchmark_filter=Contacts --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include "engine/model/paper_models.h"
#include "engine/transient/simulate.h"

namespace {

studyrun::model::Model Shaft(bool two) {
  auto m = studyrun::model::PaperSimpleShaft(7, 3.01);
  m.contact.stiffness = 1e9;
  if (two) {  // contact 2 at 3L/4: the first's contact law and point-mass stator
    studyrun::model::ContactRecord r;
    r.location = 9.03;
    r.radius = m.rotor.radius;
    r.clearance = m.contact.clearance;
    r.friction = m.contact.friction;
    r.stiffness = m.contact.stiffness;
    const auto& s = std::get<studyrun::model::PointMassStator>(m.stator.kind);
    r.stator_mass = s.mass;
    r.stator_stiffness = s.stiffness;
    r.stator_damping = s.damping;
    m.more_contacts = {r};
    // What the model's builder sets from more_contacts: the shapes there.
    std::get<studyrun::model::UniformBeamRotor>(m.rotor.kind).more_contact_locations = {r.location};
  }
  return m;
}

void RunContacts(benchmark::State& state, bool two) {
  const auto m = Shaft(two);
  studyrun::transient::TransientConfig config;
  config.duration_s = 10;
  config.initial_eccentricity = 1.0005;
  config.initial_precession_hz = -5;
  long steps = 0;
  for (auto _ : state) {
    auto r = studyrun::transient::SimulateRun(m, config, 360);
    if (r.failed) state.SkipWithError(r.error.c_str());
    steps = r.steps;
    benchmark::DoNotOptimize(r);
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["s_per_step"] = benchmark::Counter(static_cast<double>(steps * state.iterations()),
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ContactsOneAtQuarterSpan(benchmark::State& state) { RunContacts(state, false); }
void BM_ContactsTwoAtQuarterSpans(benchmark::State& state) { RunContacts(state, true); }
BENCHMARK(BM_ContactsOneAtQuarterSpan)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactsTwoAtQuarterSpans)->Unit(benchmark::kMillisecond);

}  // namespace
