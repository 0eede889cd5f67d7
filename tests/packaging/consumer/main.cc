// Runs one case of the paper's simple shaft through the installed engine:
// a study from text, its plan, the case evaluated, and the run stored.
#include <cstdio>

#include "engine/run/evaluate_case.h"
#include "engine/run/runner.h"
#include "engine/store/result_store.h"
#include "engine/study/plan.h"
#include "engine/study/study_reader.h"

int main(int argc, char** argv) {
  const char* text = R"(study: consumer
model:
  rotor: {type: uniform_beam, length: 12.04, diameter: 0.1778, density: 7833, youngs_modulus: 2.068e11,
          modes: 7, damping_ratio: 0.005, contact_location: 6.02, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25}
analyses:
  analytic: {max_frequency_hz: 50}
)";
  const auto study = studyrun::study::ParseStudy(text, "consumer.yaml");
  const studyrun::study::Plan plan(study);
  const auto result = studyrun::run::EvaluateCase(study, plan.Case(0));
  if (result.Failed() || !result.analytic || !result.analytic->whirl.whip_hz) return 1;
  std::printf("whip %.3f Hz\n", *result.analytic->whirl.whip_hz);
  if (argc > 1) {
    studyrun::store::ResultStore sink(argv[1]);
    const auto summary = studyrun::run::RunStudy(plan, sink, {});
    std::printf("stored %zu case\n", summary.run);
  }
  return 0;
}
