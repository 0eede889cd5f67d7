#include "engine/study/evaluate_case.h"

#include <chrono>
#include <cmath>
#include <exception>

#include "engine/analytic/receptance.h"
#include "engine/analytic/synchronous.h"
#include "engine/analytic/whirl_bands.h"
#include "engine/model/modal_rotor.h"
#include "engine/transient/simulate.h"

namespace studyrun::study {

AnalyticCaseResult EvaluateAnalytic(const AnalyticConfig& config, const model::Model& m) {
  AnalyticCaseResult out;
  out.max_frequency_hz = config.max_frequency_hz;
  const analytic::Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  out.whirl = analytic::AnalyzeWhirl(s, m.contact.friction, config.max_frequency_hz);
  auto rolling_rpm = [&](double hz) { return analytic::RollingSpeedRpm(hz, m.contact.clearance, m.rotor.radius); };
  for (const auto& band : out.whirl.bands) out.band_rpm.emplace_back(rolling_rpm(band.low_hz), rolling_rpm(band.high_hz));
  if (out.whirl.whip_hz) out.onset_rpm = rolling_rpm(*out.whirl.whip_hz);
  for (int i = 1; i <= config.curve_points; ++i) {
    const double f = config.max_frequency_hz * i / config.curve_points;
    const auto v = s.Backward(2 * M_PI * f);
    out.curve.push_back({f, v.real() != 0 ? -v.imag() / v.real() : NAN, v.real(), v.imag()});
  }
  for (double rpm : config.synchronous_speeds_rpm) {
    const double omega = rpm * 2 * M_PI / 60;
    const auto solutions =
        analytic::SolveSynchronousRub(s, omega, m.rotor.imbalance, m.contact.clearance, m.contact.friction);
    if (solutions.empty()) out.synchronous.push_back({rpm, 0, NAN, NAN});
    for (size_t k = 0; k < solutions.size(); ++k)
      out.synchronous.push_back({rpm, static_cast<int>(k + 1), solutions[k].normal_force_n, solutions[k].phase_rad});
  }
  return out;
}

CaseResult EvaluateCase(const Study& study, const model::ParameterSet& values) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult r;
  try {
    const model::Model m = model::BuildModel(values);
    if (study.analytic) r.analytic = EvaluateAnalytic(*study.analytic, m);
    if (study.transient) {
      const auto& speeds = study.transient->speed_profile ? std::vector<double>{study.transient->speed_profile->from_rpm}
                                                          : study.transient->speeds_rpm;
      // One task per speed: idle worker threads pick them up, so a study of few
      // cases and many speeds still uses every core. Each run writes its own
      // slot: the order and the numbers do not depend on scheduling.
      r.transient.resize(speeds.size());
      const auto n = static_cast<long>(speeds.size());
#pragma omp taskloop grainsize(1) default(shared)
      for (long i = 0; i < n; ++i)
        r.transient[static_cast<size_t>(i)] = transient::SimulateRun(m, *study.transient, speeds[static_cast<size_t>(i)]);
    }
  } catch (const std::exception& e) {
    r.failed = true;
    r.error = e.what();
  }
  r.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace studyrun::study
