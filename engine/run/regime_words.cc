#include "engine/run/regime_words.h"

#include <cmath>

#include "engine/analytic/synchronous.h"
#include "engine/common/units.h"

namespace studyrun::run {

namespace {

bool NearCoupled(double hz, double pinned_hz) {
  return std::isfinite(hz) && std::abs(std::abs(hz) - pinned_hz) <= kCoupledFrequencyBand * pinned_hz;
}

}  // namespace

std::string ObservedRegime(const transient::TransientRunResult& t, std::optional<double> pinned_hz) {
  using transient::Regime;
  if (t.contacts.size() > 1) return transient::Name(t.regime);
  if (t.regime == Regime::kPartialRub && pinned_hz && *pinned_hz > 0 && t.contact_fraction >= kBouncingWhipContactFraction &&
      t.precession_hz < 0 && t.slip_ratio >= 0.05 &&
      (NearCoupled(t.precession_hz, *pinned_hz) || (t.spectrum_backward_hz < 0 && NearCoupled(t.spectrum_backward_hz, *pinned_hz))))
    return transient::Name(Regime::kBackwardWhip);
  return transient::Name(t.regime);
}

std::string ExpectedRegime(const analytic::AnalyticCaseResult& a, const model::Model& m, const analytic::Receptance& s,
                           double speed_rpm) {
  if (!m.more_contacts.empty()) return {};
  auto inside = [&](const std::pair<double, double>& band) { return speed_rpm >= band.first && speed_rpm <= band.second; };
  if (!a.band_rpm.empty() && inside(a.band_rpm.front())) return transient::Name(transient::Regime::kBackwardWhirl);
  if (m.rotor.imbalance > 0) {
    analytic::AnalyticConfig config;
    config.contact_compliance = a.contact_compliance;
    const double springs = analytic::NormalComplianceOf(config, m).LinearSprings();
    if (!analytic::SolveSynchronousRub(s, RpmToRadS(speed_rpm), m.rotor.imbalance, m.contact.clearance, m.contact.friction,
                                       springs)
             .empty())
      return transient::Name(transient::Regime::kForwardRub);
  }
  if (a.onset_rpm && a.whirl.whip_hz && speed_rpm > *a.onset_rpm) return transient::Name(transient::Regime::kBackwardWhip);
  for (const auto& band : a.band_rpm)
    if (inside(band)) return transient::Name(transient::Regime::kBackwardWhirl);
  return transient::Name(transient::Regime::kNoContact);
}

}  // namespace studyrun::run
