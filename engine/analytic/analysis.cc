#include "engine/analytic/analysis.h"

#include <algorithm>
#include <cmath>

#include "engine/analytic/anisotropy_coupling.h"
#include "engine/analytic/receptance.h"
#include "engine/analytic/synchronous.h"
#include "engine/common/units.h"
#include "engine/model/stator_description.h"

namespace studyrun::analytic {

double DerivedMaxFrequencyHz(const model::ModalRotor& rotor, const model::Stator& stator) {
  const StatorReceptance beta(stator);
  const model::StatorDescription& d = beta.description();
  double highest = 0;
  for (const auto& r : beta.resonances()) highest = std::max(highest, r.frequency);
  // The stator at the pinned frequency: its static stiffness (a series
  // spring's own) and, for a lumped one, its mass; another stator's mass is
  // left out, which can only raise the estimate.
  const double ks = d.form == model::StatorDescription::Form::kSeriesSpring ? d.stiffness : beta.static_stiffness();
  const double ms = d.lumped ? d.mass : 0.0;
  for (const auto& mode : rotor.modes) {
    highest = std::max(highest, mode.natural_frequency);
    const double phi2 = mode.shape_at_contact * mode.shape_at_contact;
    if (phi2 <= 0) continue;
    const double k = mode.natural_frequency * mode.natural_frequency / phi2, mass = 1 / phi2;  // at the contact
    highest = std::max(highest, std::sqrt((k + ks) / (mass + ms)));
  }
  return 1.25 * highest / kTwoPi;
}

NormalCompliance NormalComplianceOf(const AnalyticConfig& config, const model::Model& m) {
  NormalCompliance out;
  out.clearance = m.contact.clearance;
  const model::StatorDescription d = model::DescribeStator(m.stator);
  if (d.form == model::StatorDescription::Form::kSeriesSpring) out.springs += 1 / d.stiffness;
  if (config.contact_compliance) {
    if (m.contact.law == model::ContactLaw::kLinear) {
      out.springs += 1 / m.contact.stiffness;
    } else {
      out.hc_stiffness = m.contact.stiffness;
      out.hc_exponent = m.contact.exponent;
    }
  }
  return out;
}

std::optional<double> CompliantRollingPrecessionHz(const model::Model& m, const Receptance& s, const WhirlBand& band,
                                                   double speed_rpm) {
  AnalyticConfig compliant;
  compliant.contact_compliance = true;
  const NormalCompliance normal = NormalComplianceOf(compliant, m);
  // The rolling speed of precession hz on its orbit (+inf where there is none:
  // past a diverging edge).
  auto rpm = [&](double hz) {
    const auto n = normal.RollingForce(s.Backward(HzToRadS(hz)));
    return n ? RollingSpeedRpm(hz, m.contact.clearance + normal.Deflection(*n), m.rotor.radius) : HUGE_VAL;
  };
  double lo = band.low_hz, hi = band.high_hz;
  if (!(rpm(lo) <= speed_rpm) || !(rpm(hi) >= speed_rpm)) return std::nullopt;
  // Bisection on the sign of rpm(hz) - speed: a root whatever the shape between.
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (rpm(mid) < speed_rpm ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

AnalyticCaseResult EvaluateAnalytic(const AnalyticConfig& given, const model::Model& m, const model::ModalRotor& rotor) {
  AnalyticCaseResult out;
  out.contact_compliance = given.contact_compliance;
  AnalyticConfig config = given;
  if (!(config.max_frequency_hz > 0)) config.max_frequency_hz = DerivedMaxFrequencyHz(rotor, m.stator);
  out.max_frequency_hz = config.max_frequency_hz;
  const Receptance s(rotor, m.stator, m.contact.clearance / m.rotor.radius);  // rolling: spin = Omega C_r / r
  const NormalCompliance normal = NormalComplianceOf(config, m);
  out.whirl = AnalyzeWhirl(s, m.contact.friction, config.max_frequency_hz, normal);
  // Rolling without slip, omega r = Omega |e|: |e| = C_r (rigid, Eq. 12), or
  // with the contact's compliance C_r + delta(N) of the rolling orbit, which
  // grows without bound at an edge where the amplitude diverges (or, for a
  // Hunt-Crossley exponent < 1, stays finite where the orbit folds).
  auto rolling_rpm = [&](double hz, bool diverges) {
    if (!config.contact_compliance) return RollingSpeedRpm(hz, m.contact.clearance, m.rotor.radius);
    if (diverges) {  // a Hunt-Crossley law of exponent < 1 folds at a finite orbit; else it diverges
      const auto fold = normal.FoldForce();
      return fold ? RollingSpeedRpm(hz, m.contact.clearance + normal.Deflection(*fold), m.rotor.radius) : HUGE_VAL;
    }
    const auto n = normal.RollingForce(s.Backward(HzToRadS(hz)));
    if (!n) return HUGE_VAL;
    return RollingSpeedRpm(hz, m.contact.clearance + normal.Deflection(*n), m.rotor.radius);
  };
  for (const auto& band : out.whirl.bands)
    out.band_rpm.emplace_back(rolling_rpm(band.low_hz, false), rolling_rpm(band.high_hz, band.diverges));
  if (out.whirl.whip_hz) {
    bool diverges = false;
    for (const auto& band : out.whirl.bands) diverges = diverges || (band.high_hz == *out.whirl.whip_hz && band.diverges);
    out.onset_rpm = rolling_rpm(*out.whirl.whip_hz, diverges);
  }
  out.whip_search = JudgeWhipSearch(s, m.contact.friction, config.max_frequency_hz, normal, out.whirl,
                                    WhipProbeFrequencyHz(rotor, m.stator, normal));
  out.whip_mode = IdentifyWhipMode(m, rotor, out.whirl);
  out.anisotropy_coupling = AnisotropyCoupling(s, out.whirl, config.max_frequency_hz);
  for (int i = 1; i <= config.curve_points; ++i) {
    const double f = config.max_frequency_hz * i / config.curve_points;
    const auto v = s.Backward(HzToRadS(f));
    out.curve.push_back({f, v.real() != 0 ? -v.imag() / v.real() : NAN, v.real(), v.imag()});
  }
  for (double rpm : config.synchronous_speeds_rpm) {
    const auto solutions =
        SolveSynchronousRub(s, RpmToRadS(rpm), m.rotor.imbalance, m.contact.clearance, m.contact.friction, normal.LinearSprings());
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
