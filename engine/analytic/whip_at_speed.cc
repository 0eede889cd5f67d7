#include "engine/analytic/whip_at_speed.h"

#include <cmath>

#include "engine/analytic/receptance.h"
#include "engine/common/units.h"

namespace studyrun::analytic {

std::optional<double> WhipAtSpeedHz(const AnalyticCaseResult& a, const AnalyticConfig& config, const model::Model& m,
                                    const model::ModalRotor& rotor, double speed_rpm) {
  if (!a.whirl.whip_hz) return std::nullopt;
  if (rotor.gyroscopic.empty()) return a.whirl.whip_hz;  // no spin in the receptance: rolling or running, the same
  const NormalCompliance normal = NormalComplianceOf(config, m);
  const double omega = RpmToRadS(speed_rpm);
  // The whip of the receptance with spin kappa Omega, kappa = omega / Omega (Omega in Hz here).
  auto whip = [&](double hz) -> std::optional<double> {
    const Receptance s(rotor, m.stator, omega / HzToRadS(hz));
    return AnalyzeWhirl(s, m.contact.friction, a.max_frequency_hz, normal).whip_hz;
  };
  // F(x) = whip(x) - x = 0, secant from the rolling whip and one fixed-point step.
  double x0 = *a.whirl.whip_hz;
  auto w0 = whip(x0);
  if (!w0) return std::nullopt;
  double f0 = *w0 - x0, x1 = *w0;
  for (int i = 0; i < 60; ++i) {
    const auto w1 = whip(x1);
    if (!w1) return std::nullopt;
    const double f1 = *w1 - x1;
    if (std::abs(f1) <= 1e-10 * x1) return *w1;
    const double x2 = f1 != f0 ? x1 - f1 * (x1 - x0) / (f1 - f0) : *w1;
    x0 = x1;
    f0 = f1;
    x1 = x2 > 0 ? x2 : *w1;
  }
  return std::nullopt;
}

}  // namespace studyrun::analytic
