#pragma once
// Receptances of the extended Black model (Eqs. 7, 27), evaluated at a
// backward precession Omega: S(Omega) = alpha(b, -Omega) + beta(-Omega).
//
// A rotor whose modes are coupled (a finite-element rotor with bearing
// damping or gyroscopic moments, modal_rotor.h) has
//   alpha(b, w; spin) = Phi_b^T (Lambda - w^2 I + j w D + w spin G)^{-1} Phi_b.
// Along backward rolling, w = -Omega and spin = kappa Omega with
// kappa = C_r / r (rolling without slip), so the dynamic stiffness is
// Lambda - Omega^2 (I + kappa G) - j Omega D: still a function of Omega alone.
// The constructor diagonalises Lambda against I + kappa G once; the modes
// that stay uncoupled after that (all of them when D becomes diagonal) are
// summed as in Eq. (27), and a damped block that stays coupled is solved per
// frequency.
//
// A rotor on anisotropic or cross-coupled supports (ModalRotor::Anisotropic)
// has no circular orbit: its alpha is the backward directional receptance
// a_b(Omega) = a_d(-Omega) of directional_receptance.h at spin kappa Omega,
// the approximation Black's analysis then reads (exact for isotropic
// supports), and BackwardCoupling gives the forward-backward part a_fb that
// says how far the circular orbit is from the real one.
#include <complex>
#include <memory>
#include <vector>

#include "engine/analytic/directional_receptance.h"
#include "engine/analytic/stator_receptance.h"
#include "engine/model/modal_rotor.h"

namespace studyrun::analytic {

using Complex = std::complex<double>;

class Receptance {
 public:

  /// `spin_per_precession` is kappa = C_r / r, the spin per unit backward
  /// precession in rolling (used only when the rotor has gyroscopic coupling).
  Receptance(const model::ModalRotor& rotor, const model::Stator& stator, double spin_per_precession = 0);

  /// Rotor receptance at the contact for a precession w at spin w (synchronous
  /// whirl, the synchronous rub), Eq. (27) with the correct damping term:
  /// alpha(b, w) = sum_i Phi_i(b)^2 / (omega_ni^2 - w^2 + 2 j zeta_i omega_ni w);
  /// a coupled rotor: the full solve above with spin = w.  [m/N]
  Complex Rotor(double w) const;
  /// Cross receptance from the imbalance plane z_u to the contact b, the same way:
  /// sum_i Phi_i(b) Phi_i(z_u) / (omega_ni^2 - w^2 + 2 j zeta_i omega_ni w).  [m/N]
  Complex RotorCross(double w) const;
  /// Stator receptance beta(w) of the stator's type (stator_receptance.h);
  /// a point-mass stator's is Eq. (7): 1 / (k_s - m_s w^2 + j c_s w).  [m/N]
  Complex Stator(double w) const;
  /// The stator's compliance along the contact normal only (rotor_only: 1 / k_s).
  double StatorNormalCompliance() const { return stator_.normal_compliance(); }
  /// S(Omega) = alpha(-Omega) + beta(-Omega) for a backward precession Omega [rad/s],
  /// the rotor spinning at the rolling speed kappa Omega.
  Complex Backward(double omega) const {
    const Complex s = ModalSum(-omega) + Stator(-omega);
    if (directional_) return s + directional_->Rolling(omega).direct;
    return coupled_block_ ? s + CoupledBlock(omega) : s;
  }
  /// Anisotropic supports: the forward-backward coupling receptance a_fb at
  /// backward precession Omega (Z = a_b F e^{-j Omega t} + a_fb conj(F)
  /// e^{j Omega t}); 0 for isotropic ones.
  Complex BackwardCoupling(double omega) const {
    return directional_ ? directional_->Rolling(omega).coupling : Complex(0);
  }
  /// The rotor's supports are anisotropic or cross-coupled (BackwardCoupling may be nonzero).
  bool Anisotropic() const { return directional_ != nullptr; }
  /// W(Omega) S(Omega), finite everywhere: W = prod_p d_p^2 over the undamped
  /// resonances p (a rotor mode with zeta_i = 0, or an undamped stator
  /// mode), d_p = (omega_p^2 - Omega^2) / (omega_p^2 + Omega^2) in (-1, 1].
  /// W > 0 away from the poles, so W S has the signs of S (and the same
  /// mu* = -Im S / Re S); at a pole it is continuous and crosses zero where S
  /// jumps through infinity. Equals Backward() when there is no undamped pole.
  Complex BackwardPoleFree(double omega) const {
    return poles_.empty() ? Backward(omega) : BackwardPoleFreeWithPoles(omega);
  }
  /// W(Omega) of BackwardPoleFree (1 without undamped poles), > 0 away from them.
  double PoleWeight(double omega) const;
  /// BackwardPoleFree at n frequencies at once, into re[] and im[]: the same
  /// operations in the same order for each sample (the results are those of
  /// the one-at-a-time call, bit for bit), arranged so that the compiler
  /// vectorises over the samples.
  void BackwardPoleFree(const double* omega, size_t n, double* re, double* im) const;

  /// Frequencies [rad/s] near which S varies fast (the rotor modes along
  /// rolling: damped and speed-dependent for a coupled rotor; for a massive
  /// stator, sqrt(k_s/m_s), and every stator mode), each with the relative half-width (damping
  /// ratio) of its peak. Used to place samples where band edges can hide.
  struct Resonance {
    double frequency;
    double damping_ratio;
  };
  std::vector<Resonance> Resonances() const;

  /// True when some damping makes Im S > 0 for every Omega > 0.
  bool IsDamped() const;

 private:
  Complex BackwardPoleFreeWithPoles(double omega) const;
  /// sum over terms_ of residue / (w2 - w^2 + j two_zeta_w w): Eq. (27).
  Complex ModalSum(double w) const;
  /// The coupled damped block's alpha(-Omega) along rolling.
  Complex CoupledBlock(double omega) const;
  /// Phi_b^T A^{-1} x with A = Lambda - w^2 I + j w D + w^2 G (spin = w).
  Complex SynchronousSolve(double w, bool cross) const;
  struct Coupled;

  struct Term {
    double w2;        // omega_ni^2
    double two_zeta_w;  // 2 zeta_i omega_ni
    double residue;   // Phi_i(b)^2
    double cross;     // Phi_i(b) Phi_i(z_u)
    double w;         // omega_ni
    double zeta;
  };
  std::vector<Term> terms_;
  StatorReceptance stator_;
  // A lumped stator (Black's point mass, Eq. 7; massless, Eq. 13): beta inline
  // in the vectorised sweep.
  struct Lumped {
    double mass = 0, stiffness = 0, damping = 0;
  };
  bool point_mass_stator_ = false;
  Lumped point_mass_;
  // omega_p^2 of each undamped resonance: the rotor's, then the stator's.
  std::vector<double> poles_;
  // A coupled rotor: its modal matrices (for Rotor(w)) and the block of modes
  // that stays coupled along rolling (null when none does).
  std::shared_ptr<const Coupled> coupled_;
  std::shared_ptr<const Coupled> coupled_block_;
  // Anisotropic supports: every rotor term is in here (terms_ is empty).
  std::shared_ptr<const DirectionalReceptance> directional_;
  double kappa_ = 0;
  std::vector<Resonance> block_resonances_;
};

// ModalSum() and Stator() are evaluated hundreds of times per case: inline.
inline Complex Receptance::Rotor(double w) const {
  if (directional_) return directional_->At(w, w).direct;
  return coupled_ ? SynchronousSolve(w, false) : ModalSum(w);
}

inline Complex Receptance::ModalSum(double w) const {
  // residue / (a + j c) = residue (a - j c) / (a^2 + c^2), summed in mode order.
  double re = 0, im = 0;
  const double w_sq = w * w;
  for (const auto& t : terms_) {
    const double a = t.w2 - w_sq;
    const double c = t.two_zeta_w * w;
    const double scale = t.residue / (a * a + c * c);
    re += a * scale;
    im -= c * scale;
  }
  return {re, im};
}

inline Complex Receptance::Stator(double w) const {
  if (!point_mass_stator_) return stator_.At(w);
  const double a = point_mass_.stiffness - point_mass_.mass * w * w;
  const double c = point_mass_.damping * w;
  const double d = a * a + c * c;
  return {a / d, -c / d};
}

}  // namespace studyrun::analytic
