#pragma once
// The analytic analysis of a model with several contacts (issue 22,
// contract section "Several contacts"), after Childs & Kumar (ASME
// GT2011-45081):
//
// - The receptance matrix S(Omega) between the contacts (receptance_matrix.h).
// - The rolling solutions with every contact rolling at once. One spin omega
//   rolls contact k at Omega = omega r_k / C_k, so they exist only when every
//   contact has the same r / C_r (relative tolerance kRatioTolerance). With
//   contact displacements e_k = s_k C_k e^{j gamma} (family in_phase: s_k = 1;
//   anti_phase: s_k = +1, -1, +1, ... along the list) the contact forces are
//   F = S^{-1} e, and each contact's effective receptance
//     S_k^eff = s_k C_k e^{j gamma} / F_k
//   (one contact: S^eff = S) must satisfy Eq. (12): Re S_k^eff < 0 (a normal
//   force N_k > 0) and 0 <= mu_k* = -Im S_k^eff / Re S_k^eff <= mu_k (a
//   friction |f_k| <= mu_k N_k in the backward-rolling sense). A band of the
//   family is where every contact rolls; its whip is, as for one contact, the
//   upper edge of the last band below the first +inf -> -inf jump of any
//   contact's mu_k*, with its onset from rolling kinematics omega = Omega C_k / r_k.
//   The contacts are rigid along the normal here (Eq. 12): with a normal
//   compliance delta_k the orbits C_k + delta_k(N_k) differ, and one spin
//   rolls every contact only by coincidence.
// - Each contact's own single-contact analysis (family single_k): the model
//   seen from contact k alone, EvaluateAnalytic's path for one contact.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/analytic/analysis.h"

namespace studyrun::analytic {

class ReceptanceMatrix;

/// r / C_r of two contacts are equal when they differ by at most this, relatively.
constexpr double kRatioTolerance = 1e-9;

/// The reason stored when no simultaneous rolling solution exists.
inline constexpr const char* kUnequalRatio = "unequal_radius_to_clearance";

/// mu_k*(Omega) of one contact in a family (analyses.analytic.curve_points):
/// its S_k^eff (single_k: its S), as friction_curve for one contact.
struct ContactCurvePoint {
  size_t contact = 0;  ///< 1 = the first listed
  FrictionCurvePoint point;
};

/// S_kl(Omega) at a curve frequency, k <= l (S is symmetric); contacts from 1.
struct ReceptancePoint {
  int i = 0;  ///< 1 .. curve_points
  double frequency_hz = 0;
  size_t k = 0, l = 0;
  Complex s;
};

struct ContactFamily {
  std::string name;  ///< in_phase, anti_phase, single_2, single_3, ... (contacts count from 1)
  double max_frequency_hz = 0;
  std::vector<WhirlBand> bands;
  std::vector<std::pair<double, double>> band_rpm;  ///< rolling speeds of each band's edges [rpm]
  std::optional<double> whip_hz, onset_rpm;
  std::optional<double> sign_change_hz;  ///< the first +inf -> -inf jump of any contact's mu_k*
  std::vector<ContactCurvePoint> curve;  ///< with curve_points: each contact's, contact by contact
};

struct ContactFamilies {
  size_t contacts = 0;
  /// Every contact has the same r / C_r: the families in_phase and anti_phase exist.
  bool simultaneous = false;
  std::string reason;         ///< empty, or kUnequalRatio
  double ratio_spread = 0;    ///< max_k |(r/C)_k / (r/C)_1 - 1|
  /// in_phase and anti_phase (when simultaneous), then single_2 ... single_n;
  /// single_1 is the case's own analytic result (contact 1 is the shorthand's).
  std::vector<ContactFamily> families;
  /// With curve_points: the receptance matrix at the curve frequencies up to
  /// the simultaneous families' sweep end, at contact 1's rolling spin (C_1 / r_1).
  std::vector<ReceptancePoint> receptance;
};

/// The family's signs s_k: in_phase all +1, anti_phase +1, -1, +1, ...
std::vector<double> FamilySigns(const std::string& family, size_t contacts);

/// S_k^eff = e_k / F_k, F = S^{-1} e, e_k = s_k C_k, at a backward precession
/// Omega [rad/s] (NaN parts where S is singular) [m/N].
std::vector<Complex> EffectiveReceptances(const ReceptanceMatrix& s, const std::vector<double>& e, double omega);

/// The one-contact model of contact c (0 = the shorthand's): its place,
/// radius, contact law and stator, no other contact.
model::Model ModelAtContact(const model::Model& m, size_t c);

/// Contact c's single-contact analysis: EvaluateAnalytic of ModelAtContact
/// on model::AtContact(rotor, c).
AnalyticCaseResult EvaluateSingleContact(const AnalyticConfig& config, const model::Model& m,
                                         const model::ModalRotor& rotor, size_t c);

/// The families of a model with more than one contact (rotor: its modal
/// rotor, the shapes at every contact). max_frequency_hz: the study's, else
/// each single analysis derives its own and the simultaneous families use
/// the highest of those.
ContactFamilies EvaluateContactFamilies(const AnalyticConfig& config, const model::Model& m,
                                        const model::ModalRotor& rotor);

}  // namespace studyrun::analytic
