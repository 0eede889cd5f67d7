#pragma once
// The stator receptance beta(w), the stator half of S = alpha + beta in
// Eqs. (7), (12), read from the stator's description
// (model/stator_description.h); for the stator types (contract section
// "Stator types") it is:
//   point_mass  beta = 1 / (k_s - m_s w^2 + j c_s w)               Eq. (7); m_s = 0: Eq. (13)
//   rotor_only  beta = 0: the stator does not move (Yu et al., Eq. 17); its
//               spring k_s acts only along the normal, in series with the
//               contact (normal_compliance() = 1 / k_s)
//   nested      beta = 1 / D_1, D_N = -m_N w^2 + s_N,
//               D_i = -m_i w^2 + s_i D_{i+1} / (s_i + D_{i+1}), s_i = k_i + j w c_i
//               (layers in series from the contact outward)
//   modal       beta = sum_j 1 / (m_j (w_j^2 - w^2 + 2 j zeta_j w_j w))
// A stator with natural frequencies is also held as modal terms
// residue / (w_j^2 - w^2 + j 2 zeta_j w_j w) where that is exact (point
// mass, modal, an undamped nested chain): the receptance then handles its
// undamped poles like the rotor's.
#include <complex>
#include <vector>

#include "engine/model/model.h"
#include "engine/model/stator_description.h"

namespace studyrun::analytic {

class StatorReceptance {
 public:
  using Complex = std::complex<double>;

  struct Term {
    double w2;          ///< w_j^2 [rad^2/s^2]
    double two_zeta_w;  ///< 2 zeta_j w_j [rad/s]
    double residue;     ///< 1 / m_j [1/kg]
  };

  explicit StatorReceptance(const model::Stator& stator);
  explicit StatorReceptance(model::StatorDescription description);

  /// beta(w) [m/N] at a (signed) precession w [rad/s].
  Complex At(double w) const;
  /// The part of beta(w) that is not held as terms(): a massless stator
  /// 1 / (k_s + j c_s w), a damped chain's recursion; 0 else.
  Complex Rest(double w) const;
  const std::vector<Term>& terms() const { return terms_; }

  /// The stator's compliance along the contact normal only, in series with
  /// the contact: 1 / k_s of the series spring (rotor_only), 0 else [m/N].
  double normal_compliance() const { return normal_compliance_; }
  /// Static stiffness 1 / beta(0) [N/m] (infinite for rotor_only).
  double static_stiffness() const { return description_.static_stiffness; }
  /// The description it reads.
  const model::StatorDescription& description() const { return description_; }

  /// Natural frequencies [rad/s] with their damping ratios (the resonances
  /// where beta varies fast); a damped nested chain's are its undamped
  /// frequencies with each mode's diagonal damping share.
  struct Resonance {
    double frequency, damping_ratio;
  };
  const std::vector<Resonance>& resonances() const { return resonances_; }
  /// Some stator damping makes Im beta(-Omega) > 0 for Omega > 0.
  bool damped() const { return description_.damped; }

 private:
  model::StatorDescription description_;
  std::vector<Term> terms_;
  std::vector<Resonance> resonances_;
  bool recursion_ = false;  // a damped chain: beta from the recursion
  double normal_compliance_ = 0;
};

}  // namespace studyrun::analytic
