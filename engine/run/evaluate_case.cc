#include "engine/run/evaluate_case.h"

#include <chrono>
#include <exception>

#include "engine/analytic/analysis.h"
#include "engine/analytic/modal_analysis.h"
#include "engine/common/units.h"
#include "engine/model/modal_rotor.h"
#include "engine/transient/simulate.h"

namespace studyrun::run {

results::CaseResult EvaluateCase(const study::Study& study, const model::ParameterSet& values, bool validated) {
  const auto start = std::chrono::steady_clock::now();
  results::CaseResult r;
  try {
    const model::Model m = validated ? model::BuildValidModel(values) : model::BuildModel(values);
    model::ModalRotor modes = model::MakeModalRotor(m.rotor);
    for (size_t k = 0; k < modes.modes.size(); ++k) {
      const double w = modes.modes[k].natural_frequency;
      r.rotor_modes.push_back({w / kTwoPi, modes.Damping(k, k) / (2 * w), modes.modes[k].shape_at_contact});
    }
    if (study.modal) r.modal = analytic::EvaluateModal(*study.modal, m);
    if (study.analytic) r.analytic = analytic::EvaluateAnalytic(*study.analytic, m, modes);
    if (study.transient) {
      const transient::RubModel rub = transient::MakeRubModel(m, std::move(modes));
      const auto& speeds = study.transient->speed_profile ? std::vector<double>{study.transient->speed_profile->from_rpm}
                                                          : study.transient->speeds_rpm;
      // One task per speed: idle worker threads pick them up, so a study of few
      // cases and many speeds still uses every core. Each run writes its own
      // slot: the order and the numbers do not depend on scheduling.
      r.transient.resize(speeds.size());
      const auto n = static_cast<long>(speeds.size());
#pragma omp taskloop grainsize(1) default(shared)
      for (long i = 0; i < n; ++i)
        r.transient[static_cast<size_t>(i)] = transient::SimulateRun(rub, *study.transient, speeds[static_cast<size_t>(i)]);
    }
  } catch (const std::exception& e) {
    r.failed = true;
    r.error = e.what();
  }
  r.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace studyrun::run
