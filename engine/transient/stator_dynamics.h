#pragma once
// The stator's equations in the transient, read from the stator's
// description (model/stator_description.h), the same one the analytic
// receptance reads; for the stator types (contract section "Stator types"):
//   point_mass, m_s > 0   m_s Z_s'' + c_s Z_s' + k_s Z_s = -F_r            (Eq. 3)
//   point_mass, m_s = 0   c_s Z_s' + k_s Z_s = -F_r: Black's massless stator
//                         (Eq. 13), deflected by the normal and the friction
//                         force. Its one state is the tangential deflection y
//                         in the contact frame; the normal deflection follows
//                         quasi-statically (RubSystem::SolveMasslessStator).
//                         Without damping, for fixed-direction friction, its
//                         position is algebraic (RubSystem::SolveAlgebraicStator)
//   rotor_only            no motion: k_s in series with the contact (ContactLaw)
//   nested                M q'' + C q' + K q = -F_r e_1, layers in series, Z_s = q_1
//   modal                 m_j (q_j'' + 2 zeta_j w_j q_j' + w_j^2 q_j) = -F_r, Z_s = sum_j q_j
// The second-order types share one form: M q'' + C q' + K q = -F_r p, Z_s = p^T q,
// with M diagonal and K, C at most tridiagonal.
// Slots in the state (complex values as re, im): q (2 per dof), then q' (2 per dof).
#include <complex>
#include <vector>

#include "engine/model/model.h"
#include "engine/model/stator_description.h"

namespace studyrun::transient {

inline constexpr int kMaxStatorDofs = 8;

class StatorDynamics {
 public:
  using Complex = std::complex<double>;

  /// Throws std::invalid_argument for a stator the transient cannot run (more
  /// than kMaxStatorDofs layers or modes).
  explicit StatorDynamics(const model::Stator& stator);
  explicit StatorDynamics(const model::StatorDescription& description);

  int dofs() const { return dofs_; }
  int slots() const { return 4 * dofs_; }
  bool fixed() const { return dofs_ == 0; }      ///< rotor_only
  bool massless() const { return massless_; }  ///< Black's massless point mass: slot 0 holds y
  double stiffness() const { return stiffness_; }  ///< k_s of the massless stator
  double damping() const { return damping_; }      ///< c_s of the massless stator

  /// Z_s = p^T q and Z_s' = p^T q' (not for the massless stator). Inline:
  /// called at every right-hand-side evaluation.
  Complex Position(const double* slots) const {
    Complex z = 0;
    for (int i = 0; i < dofs_; ++i) z += p_[i] * Complex(slots[2 * i], slots[2 * i + 1]);
    return z;
  }
  Complex Velocity(const double* slots) const { return Position(slots + 2 * dofs_); }

  /// d slots / dt under the force on the stator f_s = -F_r; the massless
  /// stator's rate y' is given (solved with the contact).
  void Derivative(const double* slots, Complex force_on_stator, double massless_rate, double* out) const;

  /// The steady orbit under f_s e^{j w t}: q = (K - w^2 M + j w C)^{-1} p f_s,
  /// q' = j w q; the massless stator's Z_s = f_s / (k_s + j w c_s), returned.
  Complex Orbit(Complex force_on_stator, double w, double* slots) const;

 private:
  int dofs_ = 0;
  bool massless_ = false;
  double stiffness_ = 0, damping_ = 0;
  // Second order: diagonal M, tridiagonal K and C (sub/super diagonal equal), p.
  double mass_[kMaxStatorDofs] = {};
  double k_diag_[kMaxStatorDofs] = {}, k_off_[kMaxStatorDofs] = {};
  double c_diag_[kMaxStatorDofs] = {}, c_off_[kMaxStatorDofs] = {};
  double p_[kMaxStatorDofs] = {};
};

}  // namespace studyrun::transient
