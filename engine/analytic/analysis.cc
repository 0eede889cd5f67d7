#include "engine/analytic/analysis.h"

#include <cmath>

#include "engine/analytic/receptance.h"
#include "engine/analytic/synchronous.h"
#include "engine/common/units.h"

namespace studyrun::analytic {

AnalyticCaseResult EvaluateAnalytic(const AnalyticConfig& config, const model::Model& m, const model::ModalRotor& rotor) {
  AnalyticCaseResult out;
  out.max_frequency_hz = config.max_frequency_hz;
  const Receptance s(rotor, m.stator, m.contact.clearance / m.rotor.radius);  // rolling: spin = Omega C_r / r
  out.whirl = AnalyzeWhirl(s, m.contact.friction, config.max_frequency_hz);
  auto rolling_rpm = [&](double hz) { return RollingSpeedRpm(hz, m.contact.clearance, m.rotor.radius); };
  for (const auto& band : out.whirl.bands) out.band_rpm.emplace_back(rolling_rpm(band.low_hz), rolling_rpm(band.high_hz));
  if (out.whirl.whip_hz) out.onset_rpm = rolling_rpm(*out.whirl.whip_hz);
  for (int i = 1; i <= config.curve_points; ++i) {
    const double f = config.max_frequency_hz * i / config.curve_points;
    const auto v = s.Backward(HzToRadS(f));
    out.curve.push_back({f, v.real() != 0 ? -v.imag() / v.real() : NAN, v.real(), v.imag()});
  }
  for (double rpm : config.synchronous_speeds_rpm) {
    const auto solutions = SolveSynchronousRub(s, RpmToRadS(rpm), m.rotor.imbalance, m.contact.clearance, m.contact.friction);
    if (solutions.empty()) out.synchronous.push_back({rpm, 0, NAN, NAN});
    for (size_t k = 0; k < solutions.size(); ++k)
      out.synchronous.push_back({rpm, static_cast<int>(k + 1), solutions[k].normal_force_n, solutions[k].phase_rad});
  }
  return out;
}

AnalyticCaseResult EvaluateAnalytic(const AnalyticConfig& config, const model::Model& m) {
  return EvaluateAnalytic(config, m, model::MakeModalRotor(m.rotor));
}

}  // namespace studyrun::analytic
