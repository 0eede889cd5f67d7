#pragma once
// The analytic analysis of one case (analyses.analytic of a study): whirl
// bands and whip of the extended Black model, their running speeds, the
// friction curve mu*(Omega), and Black's synchronous rub.
#include <optional>
#include <utility>
#include <vector>

#include "engine/analytic/whip_diagnosis.h"
#include "engine/analytic/whirl_bands.h"
#include "engine/model/modal_rotor.h"

namespace studyrun::analytic {

struct AnalyticConfig {
  /// Upper end of the precession sweep [Hz], > 0; 0 (not written) = derived
  /// per case by DerivedMaxFrequencyHz.
  double max_frequency_hz = 0;
  int curve_points = 0;          ///< samples of mu*(Omega) stored per case (0 = none)
  std::vector<double> synchronous_speeds_rpm;  ///< speeds for Black's synchronous rub (Eqs. 4-7)
  /// The contact spring in series with the stator along the normal, and band
  /// speeds from the rolling orbit C_r + delta (off: the rigid contact of Eq. 12).
  bool contact_compliance = false;
};

struct FrictionCurvePoint {
  double frequency_hz;
  double mu_required;  ///< NaN where Re S = 0
  double re_s, im_s;   ///< [m/N]
};

struct SynchronousPoint {
  double speed_rpm;
  int branch;  ///< 1 = the (larger-N) solution, 2 = a second one where two exist; 0 = none
  double normal_force_n;
  double phase_rad;
};

struct AnalyticCaseResult {
  double max_frequency_hz = 0;
  WhirlAnalysis whirl;
  /// Running speeds [rpm] of each band's edges (rolling without slip), and the whip onset.
  std::vector<std::pair<double, double>> band_rpm;
  std::optional<double> onset_rpm;
  /// Why there is a whip or not, and what a larger sweep would do (whip_diagnosis.h).
  WhipSearchVerdict whip_search;
  /// The rotor mode the whip belongs to (with a whip only).
  std::optional<WhipMode> whip_mode;
  /// The whip frequency with the gyroscopic moments at each transient speed
  /// [rpm, Hz] (whip_at_speed.h; nullopt: no whip at that speed); filled by
  /// run/ for a study with both analyses.
  std::vector<std::pair<double, std::optional<double>>> whip_at_speed;
  /// Anisotropic or cross-coupled supports: the largest ellipticity of the
  /// contact gap's orbit over the bands (anisotropy_coupling.h), how far the
  /// circular-orbit answer is to be trusted; nullopt for isotropic supports.
  std::optional<double> anisotropy_coupling;
  /// The band speeds come from the compliant rolling orbit (contact_compliance).
  bool contact_compliance = false;
  std::vector<FrictionCurvePoint> curve;
  std::vector<SynchronousPoint> synchronous;
};

/// The sweep's upper end when the study does not give one: 1.25 times the
/// highest of every retained rotor mode, the stator's own frequencies and each
/// mode's pinned rotor-stator frequency sqrt((k_i + k_s)/(m_i + m_s)) (k_s the
/// stator's static stiffness, m_s a point mass's mass, else 0) (k_i, m_i
/// the mode's stiffness and mass at the contact: where Re S first crosses zero
/// upward and whip lives), so that no band or whip is silently left out.
double DerivedMaxFrequencyHz(const model::ModalRotor& rotor, const model::Stator& stator);

/// The normal-only compliance of a case's contact (whirl_bands.h): the
/// rotor-only stator's spring and, with contact_compliance, the contact law's.
NormalCompliance NormalComplianceOf(const AnalyticConfig& config, const model::Model& model);

/// The backward precession [Hz] inside `band` that rolls without slip at
/// `speed_rpm` on the compliant orbit, omega r = Omega (C_r + delta(N(Omega)))
/// with N(Omega) the rolling force of NormalComplianceOf with the contact's
/// compliance (the kinematics of the band speeds EvaluateAnalytic stores with
/// contact_compliance); nullopt when the band's speeds do not reach it.
std::optional<double> CompliantRollingPrecessionHz(const model::Model& model, const Receptance& s, const WhirlBand& band,
                                                   double speed_rpm);

/// The analysis of a model whose rotor is already reduced to `rotor` (throws
/// on an invalid model).
AnalyticCaseResult EvaluateAnalytic(const AnalyticConfig& config, const model::Model& model,
                                    const model::ModalRotor& rotor);
/// The same, reducing the rotor first.
AnalyticCaseResult EvaluateAnalytic(const AnalyticConfig& config, const model::Model& model);

}  // namespace studyrun::analytic
