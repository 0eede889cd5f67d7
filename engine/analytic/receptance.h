#pragma once
// Receptances of the extended Black model (Eqs. 7, 27), evaluated at a
// backward precession Omega: S(Omega) = alpha(b, -Omega) + beta(-Omega).
#include <complex>
#include <vector>

#include "engine/model/modal_rotor.h"

namespace studyrun::analytic {

using Complex = std::complex<double>;

class Receptance {
 public:
  Receptance(const model::ModalRotor& rotor, const model::Stator& stator);

  /// Rotor receptance at the contact, Eq. (27) with the correct damping term:
  /// alpha(b, w) = sum_i Phi_i(b)^2 / (omega_ni^2 - w^2 + 2 j zeta_i omega_ni w).  [m/N]
  Complex Rotor(double w) const;
  /// Cross receptance from the imbalance plane z_u to the contact b:
  /// sum_i Phi_i(b) Phi_i(z_u) / (omega_ni^2 - w^2 + 2 j zeta_i omega_ni w).  [m/N]
  Complex RotorCross(double w) const;
  /// Stator receptance, Eq. (7): beta(w) = 1 / (k_s - m_s w^2 + j c_s w).  [m/N]
  Complex Stator(double w) const;
  /// S(Omega) = alpha(-Omega) + beta(-Omega) for a backward precession Omega [rad/s].
  Complex Backward(double omega) const { return Rotor(-omega) + Stator(-omega); }

  /// Frequencies [rad/s] near which S varies fast (the rotor modes and, for a
  /// massive stator, sqrt(k_s/m_s)), each with the relative half-width (damping
  /// ratio) of its peak. Used to place samples where band edges can hide.
  struct Resonance {
    double frequency;
    double damping_ratio;
  };
  std::vector<Resonance> Resonances() const;

  /// True when some damping makes Im S > 0 for every Omega > 0.
  bool IsDamped() const;

 private:
  struct Term {
    double w2;        // omega_ni^2
    double two_zeta_w;  // 2 zeta_i omega_ni
    double residue;   // Phi_i(b)^2
    double cross;     // Phi_i(b) Phi_i(z_u)
    double w;         // omega_ni
    double zeta;
  };
  std::vector<Term> terms_;
  model::Stator stator_;
};

}  // namespace studyrun::analytic
