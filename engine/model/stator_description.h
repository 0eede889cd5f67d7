#pragma once
// One description of the stator that both analyses derive from (contract
// section "Stator types"): the stator's degrees of freedom q with their M, C,
// K and where the contact acts on them,
//   M q'' + C q' + K q = -F_r p,  Z_s = p^T q,
// M diagonal (masses), K and C assembled from springs and dampers joining a
// degree of freedom to the next one or to ground; plus the two special forms
// the paper needs, which have no degree of freedom of their own:
//   massless       Black's massless stator (Eq. 13): (k_s + j w c_s) Z_s = -F_r,
//                  deflected by the normal and the friction force
//   series_spring  Yu et al.'s rotor-only stator (Eq. 17): it does not move;
//                  k_s acts along the normal only, in series with the contact.
// The receptance beta(w) (analytic/stator_receptance.h), the transient's
// stator equations (transient/stator_dynamics.h), the synchronous rub and the
// derived max_frequency_hz read this description; DescribeStator is the one
// place that looks at the stator's type.
#include <vector>

#include <Eigen/Core>

#include "engine/model/model.h"

namespace studyrun::model {

/// A spring and a damper in parallel, joining degree of freedom `from` to
/// `to` = from + 1, or to ground (`to` = kGround).
struct StatorSpring {
  static constexpr int kGround = -1;
  int from = 0;
  int to = kGround;
  double stiffness = 0;  ///< [N/m]
  double damping = 0;    ///< [N s/m]
};

/// residue / (w2 - w^2 + j two_zeta_w w): one term of beta where the modal
/// form is exact.
struct StatorModalTerm {
  double w2;          ///< w_j^2 [rad^2/s^2]
  double two_zeta_w;  ///< 2 zeta_j w_j [rad/s]
  double residue;     ///< p-weighted 1 / m_j [1/kg]
};

/// A natural frequency [rad/s] with its damping ratio.
struct StatorResonance {
  double frequency, damping_ratio;
};

struct StatorDescription {
  enum class Form { kDynamic, kMassless, kSeriesSpring };
  Form form = Form::kSeriesSpring;

  // kDynamic: the degrees of freedom.
  std::vector<double> masses;         ///< M = diag(masses) [kg]
  std::vector<StatorSpring> springs;  ///< K and C, assembled in this order
  std::vector<double> contact;        ///< p: the contact force's share on each
  const char* dof_noun = "degrees of freedom";  ///< what a degree of freedom is to the user (layers, modes)
  /// The springs form a chain from dof 0 (the contact) outward, the last to
  /// ground, so beta = 1 / D_0 by the continued fraction of the layers.
  bool chain = false;

  /// beta = 1 / (k - m w^2 + j c w) in closed form (Eq. 7; Eq. 13 with m = 0):
  /// one mass `mass` (or none) on one spring and damper to ground.
  bool lumped = false;
  double mass = 0;       ///< the lumped mass [kg]
  double stiffness = 0;  ///< k [N/m] of the lumped, massless or series-spring form
  double damping = 0;    ///< c [N s/m] of the lumped or massless form

  /// beta's exact modal form (empty for a damped chain: its recursion).
  std::vector<StatorModalTerm> terms;
  /// The undamped natural frequencies, with each mode's damping share.
  std::vector<StatorResonance> resonances;
  double static_stiffness = 0;  ///< 1 / beta(0) [N/m] (infinite for the series spring)
  bool damped = false;          ///< some damping: Im beta(-Omega) > 0 for Omega > 0

  int dofs() const { return static_cast<int>(masses.size()); }
};

/// The description of a stator (the one function that reads its type).
StatorDescription DescribeStator(const Stator& stator);

/// Undamped modes of the degrees of freedom: M, K and C assembled dense, the
/// generalised problem K phi = w^2 M phi; mass-normalised shapes (columns).
struct StatorModes {
  Eigen::VectorXd w2;       ///< omega_j^2 [rad^2/s^2], ascending
  Eigen::MatrixXd shapes;   ///< phi_j, phi_j^T M phi_j = 1
  Eigen::MatrixXd damping;  ///< C [N s/m]
};
StatorModes DynamicModes(const std::vector<double>& masses, const std::vector<StatorSpring>& springs);

/// The stator's natural frequencies [rad/s] (undamped): none for the
/// massless and series-spring forms.
std::vector<double> StatorNaturalFrequencies(const Stator& stator);

}  // namespace studyrun::model
