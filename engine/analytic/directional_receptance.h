#pragma once
// Directional receptances of a rotor on anisotropic or cross-coupled supports
// (issue 22; modal_rotor.h, ModalRotor::Anisotropic). A force F e^{j w t} at
// the contact (w signed: w < 0 is backward precession) moves the contact as
//   Z = a_d(w) F e^{j w t} + a_c(w) conj(F) e^{-j w t}:
// a_d, the direct receptance along the force's direction of rotation, and
// a_c, the forward-backward coupling that turns a circular orbit elliptical
// (its forward and backward circles of radii |a_d F| and |a_c F|). With
// eta = A e^{j w t} + B e^{-j w t} the modal equations (ModalRotor) are the
// complex 2n x 2n system of model/directional_system.h, one solve per
// frequency: a_d = Phi_b^T A, a_c = Phi_b^T B for F = 1. Isotropic supports (B = 0) give
// a_c = 0 and a_d the one-plane receptance.
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "engine/model/directional_system.h"
#include "engine/model/modal_rotor.h"

namespace studyrun::analytic {

struct DirectionalPair {
  std::complex<double> direct;    ///< a_d [m/N]
  std::complex<double> coupling;  ///< a_c [m/N]
};

class DirectionalReceptance {
 public:
  /// `kappa` is the spin per unit backward precession along rolling (C_r / r).
  /// Throws std::invalid_argument when a mode has no damping at all (the
  /// solve has real poles there, which the band search cannot cross).
  DirectionalReceptance(const model::ModalRotor& rotor, double kappa);
  /// The pair at precession w [rad/s] and spin [rad/s], for a force at the
  /// contact, or (from_imbalance) at the imbalance plane (the response still
  /// at the contact): one dense solve.
  DirectionalPair At(double w, double spin, bool from_imbalance = false) const;
  /// The pair along rolling, At(-Omega, kappa Omega), for a backward
  /// precession Omega > 0: a sum over the rolling system's eigenvalues (see
  /// the .cc), or the dense solve where that expansion is not accurate.
  DirectionalPair Rolling(double omega) const;
  /// The rolling system's resonances (spin = kappa Omega, backward Omega > 0):
  /// the eigenvalues s of s^2 M2 + s C2 + K2 (At(-Omega, kappa Omega) with
  /// s = -j Omega), as frequency -Im s [rad/s] > 0 and damping ratio
  /// -Re s / |s|; empty when I - kappa G is singular.
  struct Resonance {
    double frequency, damping_ratio;
  };
  const std::vector<Resonance>& RollingResonances() const { return resonances_; }

 private:
  void Expand();
  model::DirectionalSystem system_;
  Eigen::VectorXd phi_b_, phi_u_;
  double kappa_ = 0;
  // The expansion: a_b = sum_k direct_k / (s - s_k), conj(a_fb) = sum_k
  // coupling_k / (s - s_k), s = -j Omega (empty: use the dense solve).
  Eigen::VectorXcd poles_, direct_residues_, coupling_residues_;
  std::vector<Resonance> resonances_;
};

}  // namespace studyrun::analytic
