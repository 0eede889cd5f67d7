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

/// Compliance along the contact normal only, in series with the stator: the
/// rotor_only stator's spring (1 / k_s, Yu et al.'s Eq. 17) and, with
/// analyses.analytic.contact_compliance, the contact law. It does not change
/// mu* (a normal force cannot change the phase of alpha + beta), but along
/// steady rolling the orbit must satisfy
///   C_r + delta(N) = N |S|^2 / (-Re S),  delta(N) = springs N [+ (N / k_NL)^(1/m)],
/// so with springs > 0 a rolling orbit exists only while |S|^2 + springs Re S > 0:
/// the band ends where its amplitude diverges (for a Jeffcott rotor on a
/// rotor-only stator, Omega = sqrt((k + k_s) / m)). A Hunt-Crossley law of
/// exponent 1 is the linear law (springs + 1/k_NL); of exponent m < 1 it cuts
/// the band where the orbit folds (FoldSlope); of m > 1 it adds no cut.
/// NormalComplianceOf (analysis.h) builds it for a case.
struct NormalCompliance {
  double springs = 0;       ///< linear springs along the normal [m/N] (1/k_s, 1/k_L)
  double hc_stiffness = 0;  ///< Hunt-Crossley contact k_NL [N/m^m] (0 = none): delta = (N / k_NL)^(1/m)
  double hc_exponent = 1.5;
  double clearance = 0;     ///< C_r [m]
  /// The normal force of the rolling orbit for S = alpha + beta at that
  /// precession (nullopt when there is none: Re S >= 0 or the amplitude diverges).
  std::optional<double> RollingForce(Complex s) const;
  /// delta(N) [m]: the normal deflection beyond the clearance.
  double Deflection(double normal_force) const;
  /// The linear springs, a Hunt-Crossley law of exponent 1 included: it is the
  /// linear law of stiffness k_NL, and gives the linear law's results exactly.
  double LinearSprings() const;
  /// The least slope a = |S|^2 / (-Re S) - LinearSprings() for which a rolling
  /// orbit exists beyond a > 0: 0 but for a Hunt-Crossley law of exponent
  /// m < 1, whose deflection grows faster than N so that the orbit ends at a
  /// fold, a N* (1 - m) = C_r at a = p (N*/k_NL)^p / N*, p = 1/m. (m > 1 always
  /// has one orbit while a > 0: it diverges only where a -> 0.)
  double FoldSlope() const;
  /// The normal force N* of the orbit at that fold (nullopt without a fold):
  /// the orbit ends there with a finite amplitude.
  std::optional<double> FoldForce() const;

 private:
  bool HuntCrossleyIsLinear() const;
};

struct WhirlBand {
  double low_hz = 0;   ///< lower band edge |Omega| [Hz]
  double high_hz = 0;  ///< upper band edge |Omega| [Hz]
  bool clipped = false;  ///< the band continues above max_frequency_hz
  bool diverges = false; ///< its upper edge is where the rolling orbit ends (NormalCompliance): it diverges, or folds
};

struct WhirlAnalysis {
  std::vector<WhirlBand> bands;  ///< ascending, disjoint, inside (0, max_frequency_hz]
  /// First whip frequency [Hz]: the upper edge of the last band that ends below
  /// the first point where mu* jumps from +inf to -inf (Re S crosses 0 upwards).
  std::optional<double> whip_hz;
  /// That first +inf -> -inf jump of mu* [Hz] (the pinned rotor-stator natural
  /// frequency), or, with a normal compliance, the first frequency where the
  /// rolling amplitude diverges when that comes first.
  std::optional<double> sign_change_hz;
  /// Lowest mu* over the first Re S < 0 region: the friction factor above which
  /// the first whirl band exists, and where [Hz].
  std::optional<double> friction_threshold;
  std::optional<double> friction_threshold_hz;
  /// Lowest mu* over every Re S < 0 region inside the sweep: the friction
  /// factor above which some whirl band exists in (0, max_frequency_hz], and
  /// where [Hz]. Never above friction_threshold; lower where a band above the
  /// first pinned frequency (no whip) needs less friction than the first one.
  /// It depends on the sweep's end when the last region runs past it (above
  /// the highest retained mode Re S < 0 and mu* falls towards 0).
  std::optional<double> any_band_friction_threshold;
  std::optional<double> any_band_friction_threshold_hz;
};

/// Bands and whip for friction factor mu (>= 0) over (0, max_frequency_hz],
/// with the amplitude limit of the whole normal compliance (the stator's own
/// and the contact's, NormalComplianceOf in analysis.h).
WhirlAnalysis AnalyzeWhirl(const Receptance& s, double mu, double max_frequency_hz, const NormalCompliance& normal);
/// The same with a rigid contact: only the stator's own normal compliance
/// (a rotor-only stator's 1 / k_s).
WhirlAnalysis AnalyzeWhirl(const Receptance& s, double mu, double max_frequency_hz);

/// A backward response other than one contact's Receptance, seen from one
/// contact: contact_families.h's effective receptance S_k^eff of a contact in
/// a family of simultaneous rolling. Its imaginary part may be negative (the
/// other contacts can feed energy into this one).
class BackwardResponse {
 public:
  virtual ~BackwardResponse() = default;
  /// A positive multiple of the response at a backward precession Omega
  /// [rad/s], finite everywhere (so it has the response's signs and mu*).
  virtual Complex PoleFree(double omega) const = 0;
  /// The same at n frequencies at once (the samples), into re[] and im[];
  /// equal to the one-at-a-time call, bit for bit (a response may share work
  /// between them, or with another contact's).
  virtual void PoleFree(const double* omega, size_t n, double* re, double* im) const;
  /// Frequencies [rad/s] near which it varies fast (Receptance::Resonances).
  virtual std::vector<Receptance::Resonance> Resonances() const = 0;
  /// Some damping acts (else mu* = 0 wherever Re < 0: Eq. (12) asks 0 < mu*).
  virtual bool IsDamped() const = 0;
};

/// AnalyzeWhirl's bands and whip for such a response X on a rigid contact
/// (no normal compliance), with the friction in the backward-rolling sense:
/// a band is where Re X < 0 and 0 <= mu* = -Im X / Re X <= mu (that is,
/// Im X >= 0 and Im X + mu Re X <= 0); sign_change_hz is the first upward
/// crossing of Re X = 0 with Im X > 0 (mu* jumps from +inf to -inf), and
/// whip_hz the upper edge of the last band ending below it. The friction
/// thresholds are not computed. The same sampling and TOMS 748 refinement.
WhirlAnalysis AnalyzeBackwardResponse(const BackwardResponse& x, double mu, double max_frequency_hz);

/// The common part of two ascending lists of disjoint bands (no diverging
/// edge); a part is clipped where both continue past the sweep's end.
std::vector<WhirlBand> IntersectBands(const std::vector<WhirlBand>& a, const std::vector<WhirlBand>& b);

/// Required friction factor mu*(Omega) = -Im S / Re S at a backward precession
/// frequency [Hz] (infinite where Re S = 0).
double RequiredFriction(const Receptance& s, double frequency_hz);

/// Running speed [rpm] at which a backward precession frequency [Hz] rolls
/// without slip: omega = Omega C_r / r (rigid contact, delta = 0).
double RollingSpeedRpm(double precession_hz, double clearance, double radius);

}  // namespace studyrun::analytic
