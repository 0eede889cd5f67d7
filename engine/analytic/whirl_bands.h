#pragma once
// Dry-friction whirl bands and the whip frequency of the extended Black model.
//
// A backward precession Omega can be sustained by dry friction mu when, Eq. (12),
//   Re S(Omega) < 0  and  0 < mu*(Omega) <= mu,   mu* = -Im S / Re S,
// with S = alpha(b, -Omega) + beta(-Omega). For a damped system Im S > 0, so the
// two conditions are exactly g(Omega) = Im S + mu Re S <= 0: g is smooth (no
// poles), and the band edges are its roots. They are bracketed on a sample set
// that is dense (geometrically) around every resonance and then refined with
// TOMS 748, so no band is missed or misplaced because of a sampling step.
#include <optional>
#include <vector>

#include "engine/analytic/receptance.h"

namespace studyrun::analytic {

struct WhirlBand {
  double low_hz = 0;   ///< lower band edge |Omega| [Hz]
  double high_hz = 0;  ///< upper band edge |Omega| [Hz]
  bool clipped = false;  ///< the band continues above max_frequency_hz
};

struct WhirlAnalysis {
  std::vector<WhirlBand> bands;  ///< ascending, disjoint, inside (0, max_frequency_hz]
  /// First whip frequency [Hz]: the upper edge of the last band that ends below
  /// the first point where mu* jumps from +inf to -inf (Re S crosses 0 upwards).
  std::optional<double> whip_hz;
  /// That first +inf -> -inf jump of mu* [Hz] (the pinned rotor-stator natural frequency).
  std::optional<double> sign_change_hz;
  /// Lowest mu* over the first Re S < 0 region: the friction factor above which
  /// the first whirl band exists, and where [Hz].
  std::optional<double> friction_threshold;
  std::optional<double> friction_threshold_hz;
};

/// Bands and whip for friction factor mu (>= 0) over (0, max_frequency_hz].
WhirlAnalysis AnalyzeWhirl(const Receptance& s, double mu, double max_frequency_hz);

/// Required friction factor mu*(Omega) = -Im S / Re S at a backward precession
/// frequency [Hz] (infinite where Re S = 0).
double RequiredFriction(const Receptance& s, double frequency_hz);

/// Running speed [rpm] at which a backward precession frequency [Hz] rolls
/// without slip: omega = Omega C_r / r (rigid contact, delta = 0).
double RollingSpeedRpm(double precession_hz, double clearance, double radius);

}  // namespace studyrun::analytic
