#pragma once
// The modal equations of a rotor on anisotropic or cross-coupled supports
// (ModalRotor::Anisotropic, modal_rotor.h) under a force F e^{j w t} (w
// signed; w < 0 backward) at spin `spin`: with eta = A e^{j w t} + B e^{-j w t}
// they split into
//   D(w) A + (B_k + j w B_c) conj(B) = Phi F,
//   conj(D(-w)) conj(B) + conj(B_k - j w B_c) A = 0,
//   D(w) = Lambda + F_k - w^2 + j w (D + F_c) + spin w G,
// a complex 2n x 2n system in (A, conj(B)), linear in F. The analytic
// analysis's directional receptances and the transient's orbit start both
// solve it.
#include <complex>

#include <Eigen/Core>

#include "engine/model/modal_rotor.h"

namespace studyrun::model {

class DirectionalSystem {
 public:
  explicit DirectionalSystem(const ModalRotor& rotor);
  int modes() const { return static_cast<int>(lambda_.size()); }
  /// The 2n x 2n matrix above (unknowns A, then conj(B)).
  Eigen::MatrixXcd At(double w, double spin) const;
  /// K2, C2, M2 of the rolling pencil s^2 M2 + s C2 + K2 (w = -Omega,
  /// spin = kappa Omega, s = -j Omega).
  void RollingPencil(double kappa, Eigen::MatrixXcd& k2, Eigen::MatrixXcd& c2, Eigen::MatrixXcd& m2) const;
  /// The smallest diagonal entry of the full damping matrix (no mode undamped when > 0).
  double LeastModalDamping() const { return damping_.diagonal().minCoeff(); }

 private:
  Eigen::VectorXd lambda_;
  Eigen::MatrixXd damping_, gyroscopic_;
  Eigen::MatrixXcd fk_, fc_, bk_, bc_;
};

}  // namespace studyrun::model
