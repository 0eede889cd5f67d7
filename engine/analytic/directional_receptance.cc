#include "engine/analytic/directional_receptance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "engine/common/units.h"

namespace studyrun::analytic {

using Complex = std::complex<double>;

DirectionalReceptance::DirectionalReceptance(const model::ModalRotor& rotor, double kappa)
    : system_(rotor), kappa_(kappa) {
  const auto n = static_cast<Eigen::Index>(rotor.modes.size());
  phi_b_.resize(n);
  phi_u_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& m = rotor.modes[static_cast<size_t>(i)];
    phi_b_(i) = m.shape_at_contact;
    phi_u_(i) = m.shape_at_imbalance;
    if (!(rotor.Damping(static_cast<size_t>(i), static_cast<size_t>(i)) > 0))
      throw std::invalid_argument(fmt::format(
          "model.rotor.damping_ratio: mode {} ({:.6g} Hz) has no damping: the analytic analysis on anisotropic "
          "supports needs every kept mode damped (a damping ratio > 0, or bearing damping that moves it)",
          i + 1, m.natural_frequency / kTwoPi));
  }
  Expand();
}

DirectionalPair DirectionalReceptance::At(double w, double spin, bool from_imbalance) const {
  const Eigen::Index n = phi_b_.size();
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(2 * n);
  rhs.head(n) = (from_imbalance ? phi_u_ : phi_b_).cast<Complex>();
  const Eigen::VectorXcd x = system_.At(w, spin).partialPivLu().solve(rhs);
  // Z = Phi_b^T (A e^{jwt} + B e^{-jwt}), B = conj(x.tail) for F = 1 (dot
  // conjugates its first argument: Phi_b is real, and conj of conj(B)).
  const Complex direct = phi_b_.cast<Complex>().dot(x.head(n));
  const Complex coupling = std::conj(phi_b_.cast<Complex>().dot(x.tail(n)));
  return {direct, coupling};
}

void DirectionalReceptance::Expand() {
  // Along rolling the system is the quadratic pencil P(s) = s^2 M2 + s C2 +
  // K2 of constant matrices (model/directional_system.h). With z = (x, s x),
  // P(s) x = r is (s I - A) z = (0, M2^-1 r), A = [0 I; -M2^-1 K2, -M2^-1 C2];
  // A = V diag(s_k) V^-1 gives x = [I 0] V diag(1 / (s - s_k)) V^-1 (0, M2^-1 r):
  // a sum of 4n simple terms per frequency instead of a 2n x 2n solve. In
  // the balanced coordinates z = (W x, s x), W = diag(omega_i) twice (as
  // whirl_modes.cc), so that the eigenvectors' two halves are alike in size:
  // A = [0 W; -M2^-1 K2 W^-1, -M2^-1 C2], x = W^-1 z.head.
  Eigen::MatrixXcd k2, c2, m2;
  system_.RollingPencil(kappa_, k2, c2, m2);
  const Eigen::Index m = k2.rows(), n = m / 2;
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(m2);
  if (!(std::abs(lu.determinant()) > 0)) return;
  Eigen::VectorXcd w(m);
  for (Eigen::Index i = 0; i < n; ++i) w(i) = w(n + i) = std::sqrt(std::max(std::abs(k2(i, i)), 1e-300));
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(2 * m, 2 * m);
  a.topRightCorner(m, m) = w.asDiagonal();
  a.bottomLeftCorner(m, m) = -lu.solve(k2) * w.cwiseInverse().asDiagonal();
  a.bottomRightCorner(m, m) = -lu.solve(c2);
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(a, /*computeEigenvectors=*/true);
  if (solver.info() != Eigen::Success) return;
  for (Eigen::Index k = 0; k < 2 * m; ++k) {
    const Complex s = solver.eigenvalues()(k);
    if (-s.imag() > 0) resonances_.push_back({-s.imag(), -s.real() / std::abs(s)});
  }
  const Eigen::MatrixXcd& v = solver.eigenvectors();
  Eigen::VectorXcd r = Eigen::VectorXcd::Zero(2 * m);
  Eigen::VectorXcd rb = Eigen::VectorXcd::Zero(m);
  rb.head(n) = phi_b_.cast<Complex>();
  r.tail(m) = lu.solve(rb);
  const Eigen::PartialPivLU<Eigen::MatrixXcd> vlu(v);
  const Eigen::VectorXcd g = vlu.solve(r);
  const Eigen::VectorXcd phi_w = phi_b_.cast<Complex>().cwiseQuotient(w.head(n));  // W^-1 on the shape
  const Eigen::RowVectorXcd p = phi_w.transpose() * v.topRows(n);
  const Eigen::RowVectorXcd q = phi_w.transpose() * v.middleRows(n, n);
  poles_ = solver.eigenvalues();
  direct_residues_ = p.transpose().cwiseProduct(g);
  coupling_residues_ = q.transpose().cwiseProduct(g);
  // An eigenvector basis near defective loses digits: keep the expansion
  // only where it matches the dense solve at every resonance and between.
  std::vector<double> checks;
  for (const auto& res : resonances_) checks.push_back(res.frequency);
  const size_t count = checks.size();
  for (size_t i = 0; i < count; ++i) checks.push_back(0.5 * checks[i]), checks.push_back(1.5 * checks[i]);
  for (double omega : checks) {
    const DirectionalPair dense = At(-omega, kappa_ * omega), sum = Rolling(omega);
    const double scale = std::abs(dense.direct) + std::abs(dense.coupling);
    if (!(std::abs(dense.direct - sum.direct) + std::abs(dense.coupling - sum.coupling) <= 1e-10 * scale)) {
      poles_.resize(0);
      return;
    }
  }
}

DirectionalPair DirectionalReceptance::Rolling(double omega) const {
  if (poles_.size() == 0) return At(-omega, kappa_ * omega);
  const Complex s(0, -omega);
  Complex direct = 0, coupling = 0;
  for (Eigen::Index k = 0; k < poles_.size(); ++k) {
    const Complex d = 1.0 / (s - poles_(k));
    direct += direct_residues_(k) * d;
    coupling += coupling_residues_(k) * d;
  }
  return {direct, std::conj(coupling)};
}

}  // namespace studyrun::analytic
