#pragma once
// The receptance matrix between several contacts (issue 22, Childs & Kumar,
// ASME GT2011-45081) at a backward precession Omega along rolling:
//   S_kl(Omega) = alpha_kl(-Omega) + delta_kl beta_k(-Omega),
//   alpha_kl(w) = sum_i Phi_i(b_k) Phi_i(b_l) / (omega_i^2 - w^2 + 2 j zeta_i omega_i w)   (Eq. 27, crossed)
// beta_k the stator of contact k (stator_receptance.h). A coupled rotor
// (ModalRotor::Uncoupled() false) is solved as Receptance does for one
// contact: Lambda diagonalised against I + kappa G at the rolling spin
// kappa Omega, the modes that stay uncoupled summed, a damped block that
// stays coupled solved per frequency (one solve for every contact at once).
// For one contact S is the 1 x 1 Receptance::Backward.
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "engine/analytic/receptance.h"
#include "engine/analytic/stator_receptance.h"
#include "engine/model/modal_rotor.h"

namespace studyrun::analytic {

class ReceptanceMatrix {
 public:
  /// Contact c of `rotor` (ModalRotor::ShapeAt) has the stator `stators[c]`;
  /// kappa = C_r / r, the spin per unit backward precession in rolling.
  ReceptanceMatrix(const model::ModalRotor& rotor, const std::vector<model::Stator>& stators, double kappa);

  size_t size() const { return contacts_; }
  /// S(Omega) [m/N] for a backward precession Omega [rad/s].
  Eigen::MatrixXcd Backward(double omega) const;
  /// The same into `out` (resized; no allocation when it has the size already).
  void Backward(double omega, Eigen::MatrixXcd& out) const;
  /// Undamped resonances (poles of S) there are: the bordered matrix below has them.
  bool HasPoles() const { return !poles_.empty(); }
  /// The bordered form of S, finite and well scaled at its undamped poles:
  ///   B = [ R        Phi c      ]      S = R + Phi diag(delta_p)^-1 Phi^T,
  ///       [ c Phi^T  -c^2 delta ]
  /// R the damped part (damped rotor terms, coupled block, the stators'
  /// damped terms and rest), Phi's columns the undamped terms' shapes at the
  /// contacts (a stator's: sqrt(residue) at its contact), delta_p =
  /// omega_p^2 - Omega^2, c_p = 1 / omega_p > 0 (a scaling that changes no
  /// sign). B [F; q] = [e; 0] solves S F = e (q = delta^-1 Phi^T F), exactly
  /// at a pole too, where S is infinite. Only the poles within 25 % of
  /// Omega^2 are borders (the others are summed into R): size contacts + those.
  void Bordered(double omega, Eigen::MatrixXcd& out) const;
  /// The frequencies [rad/s] where S varies fast, with their damping ratios:
  /// every contact's own (Receptance::Resonances of each contact alone).
  const std::vector<Receptance::Resonance>& Resonances() const { return resonances_; }
  /// Some damping acts on some contact (Receptance::IsDamped of any contact).
  bool IsDamped() const { return damped_; }

 private:
  struct Term {
    double w2, two_zeta_w;
    Eigen::MatrixXd residue;  // Phi_i Phi_i^T over the contacts (or the rolling basis' psi_i^T Phi)
    Eigen::VectorXd shape;    // Phi_i at the contacts
  };
  size_t contacts_ = 0;
  std::vector<Term> terms_;
  std::vector<StatorReceptance> stators_;
  std::vector<double> poles_;  // omega_p^2: the rotor's undamped terms, then each stator's
  // The damped block that stays coupled along rolling: nu, D, and Phi at every contact (columns).
  bool block_ = false;
  Eigen::VectorXd block_lambda_;
  Eigen::MatrixXd block_damping_, block_shapes_;
  std::vector<Receptance::Resonance> resonances_;
  bool damped_ = false;
};

}  // namespace studyrun::analytic
