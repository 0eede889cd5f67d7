#pragma once
// The lowest whirl modes of a rotor's full modal model without solving for
// all of them (issue 21, performance): shift-invert Arnoldi at s = 0 on the
// balanced first-order matrix
//   x = (W eta, eta'),  x' = A x,  A = [0 W; -W -E],  W = diag(omega_n),  E = D - j Omega G.
// A^{-1} is explicit (y2 = W^{-1} x1, y1 = -W^{-1} (x2 + E y2)): one dense
// modal matvec per step, no factorisation. Its largest eigenvalues 1/s are
// the whirl modes of smallest |s|, i.e. the lowest frequencies.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "engine/model/modal_rotor.h"
#include "engine/model/whirl_modes.h"

namespace studyrun::model {

/// The balanced first-order form of the modal equations at one spin.
class FirstOrderWhirl {
 public:
  FirstOrderWhirl(const ModalRotor& rotor, double spin_rad_s);
  Eigen::Index Modes() const { return w_.size(); }
  /// A itself (2n x 2n), for the dense solve.
  Eigen::MatrixXcd Dense() const;
  /// y = A^{-1} x.
  void ApplyInverse(const Eigen::VectorXcd& x, Eigen::VectorXcd& y) const;
  /// eta = W^{-1} x1 of a state vector, scaled to unit 2-norm.
  Eigen::VectorXcd ModalCoordinates(const Eigen::VectorXcd& x) const;

 private:
  Eigen::VectorXd w_;
  Eigen::MatrixXcd e_;
};

/// Every eigenpair with |s| <= R found by the iteration, where R is at least
/// 3 x the frequency (rad/s) of the `count`-th whirl mode of each direction
/// (overdamped ones, damping ratio >= kOverdamped, not counted): every whirl
/// mode below it that is not overdamped has |s| = |Im s| / sqrt(1 - zeta^2)
/// < 3 |Im s| and is among them. Each pair is accepted only when its Ritz
/// residual is below 1e-11 |1/s| and every Ritz value larger than it in |1/s|
/// converged too. nullopt when the iteration does not get there within half
/// the dimension (the caller then solves densely).
std::optional<std::vector<WhirlEigenpair>> ArnoldiLowestWhirl(const FirstOrderWhirl& problem, int count, bool vectors);

}  // namespace studyrun::model
