#include "engine/analytic/directional_receptance.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "engine/common/units.h"

namespace studyrun::analytic {

using Complex = std::complex<double>;

DirectionalReceptance::DirectionalReceptance(const model::ModalRotor& rotor) : system_(rotor) {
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

std::vector<DirectionalReceptance::Resonance> DirectionalReceptance::RollingResonances(double kappa) const {
  Eigen::MatrixXcd k2, c2, m2;
  system_.RollingPencil(kappa, k2, c2, m2);
  const Eigen::Index m = k2.rows();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(m2);
  if (!(std::abs(lu.determinant()) > 0)) return {};
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(2 * m, 2 * m);
  a.topRightCorner(m, m) = Eigen::MatrixXcd::Identity(m, m);
  a.bottomLeftCorner(m, m) = -lu.solve(k2);
  a.bottomRightCorner(m, m) = -lu.solve(c2);
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(a, /*computeEigenvectors=*/false);
  std::vector<Resonance> out;
  for (Eigen::Index k = 0; k < 2 * m; ++k) {
    const Complex s = solver.eigenvalues()(k);
    if (-s.imag() > 0) out.push_back({-s.imag(), -s.real() / std::abs(s)});
  }
  return out;
}

}  // namespace studyrun::analytic
