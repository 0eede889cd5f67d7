// A transient with two contacts against one contact on the same rotor (issue
// 22: two contacts cost at most 1.3x one): the paper's 7-mode simple shaft
// (k_L = 1e9 N/m) rubbing at L/4 alone, and at L/4 and 3L/4 with the same
// stator at each, 10 s simulated at 360 rpm (whip in both), the start of the
// Transient benchmarks; and a 12-mode finite-element two-disk rotor with
// damped bearings and gyroscopics (studies/two-disk-rotor.yaml's) rubbing at
// 0.366 m alone, and there and at 0.15 m, 1 s at 3000 rpm. Reports time per
// run and per integrator step (the two runs' dynamics differ: so may their
// step counts). And the shaft with its second contact out of reach.
//   build/bin/studyrun_bench --benchmark_filter=Contacts --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <string>

#include "engine/model/paper_models.h"
#include "engine/study/plan.h"
#include "engine/study/study_reader.h"
#include "engine/transient/simulate.h"

namespace {

studyrun::model::Model Shaft(bool two, double clearance_ratio = 1) {
  auto m = studyrun::model::PaperSimpleShaft(7, 3.01);
  m.contact.stiffness = 1e9;
  if (two) {  // contact 2 at 3L/4: the first's contact law and point-mass stator
    studyrun::model::ContactRecord r;
    r.location = 9.03;
    r.radius = m.rotor.radius;
    r.clearance = m.contact.clearance * clearance_ratio;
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

studyrun::model::Model TwoDisk(bool two) {
  const std::string contact = "{radius: 0.005, clearance: 0.000376, friction: 0.3, "
                              "stator: {mass: 0.5, stiffness: 1.2e5, damping: 20}, location: ";
  const std::string text =
      "study: b\nmodel:\n  rotor:\n    type: finite_element\n    beam: timoshenko\n"
      "    material: {density: 7810, youngs_modulus: 2.11e11, shear_modulus: 8.12e10}\n"
      "    sections: [{length: 0.56, diameter: 0.01, elements: 28}]\n"
      "    disks: [{location: 0.24, mass: 0.8, polar_inertia: 6.52e-4, diametral_inertia: 3.53e-4},"
      " {location: 0.32, mass: 0.8, polar_inertia: 6.52e-4, diametral_inertia: 3.53e-4}]\n"
      "    bearings: [{location: 0.0, stiffness: 2.0e6, damping: 40}, {location: 0.56, stiffness: 2.0e6, damping: 40}]\n"
      "    modes: 12\n    damping_ratio: 0.01\n    gyroscopic: true\n"
      "  contacts:\n    - " + contact + "0.366}\n" + (two ? "    - " + contact + "0.15}\n" : std::string()) +
      "analyses:\n  transient: {speeds_rpm: [3000]}\n";
  const studyrun::study::Study study = studyrun::study::ParseStudy(text, "bench.yaml");
  const studyrun::study::Plan plan(study);  // holds a reference to the study
  return studyrun::model::BuildModel(plan.Case(0).model);
}

void Run(benchmark::State& state, const studyrun::model::Model& m, const studyrun::transient::TransientConfig& config,
         double rpm) {
  long steps = 0;
  for (auto _ : state) {
    auto r = studyrun::transient::SimulateRun(m, config, rpm);
    if (r.failed) state.SkipWithError(r.error.c_str());
    steps = r.steps;
    benchmark::DoNotOptimize(r);
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["s_per_step"] = benchmark::Counter(static_cast<double>(steps * state.iterations()),
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void RunShaft(benchmark::State& state, bool two, double clearance_ratio = 1) {
  studyrun::transient::TransientConfig config;
  config.duration_s = 10;
  config.initial_eccentricity = 1.0005;
  config.initial_precession_hz = -5;
  Run(state, Shaft(two, clearance_ratio), config, 360);
}

void RunTwoDisk(benchmark::State& state, bool two) {
  studyrun::transient::TransientConfig config;
  config.duration_s = 1;
  config.initial_eccentricity = 1.0005;
  config.initial_precession_hz = -20;
  config.initial_impact_velocity = 0.05;
  Run(state, TwoDisk(two), config, 3000);
}

void BM_ContactsOneAtQuarterSpan(benchmark::State& state) { RunShaft(state, false); }
void BM_ContactsTwoAtQuarterSpans(benchmark::State& state) { RunShaft(state, true); }
// A seal that is never reached (clearance 20 C_r at 3L/4) costs its distance only.
void BM_ContactsTwoTheSecondOutOfReach(benchmark::State& state) { RunShaft(state, true, 20); }
void BM_ContactsOneOnTwoDiskFe12Modes(benchmark::State& state) { RunTwoDisk(state, false); }
void BM_ContactsTwoOnTwoDiskFe12Modes(benchmark::State& state) { RunTwoDisk(state, true); }
BENCHMARK(BM_ContactsOneAtQuarterSpan)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactsTwoAtQuarterSpans)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactsTwoTheSecondOutOfReach)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactsOneOnTwoDiskFe12Modes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactsTwoOnTwoDiskFe12Modes)->Unit(benchmark::kMillisecond);

}  // namespace
