#include "engine/model/directional_system.h"

namespace studyrun::model {

using Complex = std::complex<double>;

namespace {
Eigen::MatrixXcd Square(const std::vector<Complex>& v, Eigen::Index n) {
  if (v.empty()) return Eigen::MatrixXcd::Zero(n, n);
  Eigen::MatrixXcd m(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) m(i, j) = v[static_cast<size_t>(i * n + j)];
  return m;
}
}  // namespace

DirectionalSystem::DirectionalSystem(const ModalRotor& rotor) {
  const auto n = static_cast<Eigen::Index>(rotor.modes.size());
  lambda_.resize(n);
  damping_.resize(n, n);
  gyroscopic_.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double w = rotor.modes[static_cast<size_t>(i)].natural_frequency;
    lambda_(i) = w * w;
    for (Eigen::Index j = 0; j < n; ++j) {
      damping_(i, j) = rotor.Damping(static_cast<size_t>(i), static_cast<size_t>(j));
      gyroscopic_(i, j) = rotor.Gyroscopic(static_cast<size_t>(i), static_cast<size_t>(j));
    }
  }
  fk_ = Square(rotor.forward_stiffness, n);
  fc_ = Square(rotor.forward_damping, n);
  bk_ = Square(rotor.backward_stiffness, n);
  bc_ = Square(rotor.backward_damping, n);
}

Eigen::MatrixXcd DirectionalSystem::At(double w, double spin) const {
  const Eigen::Index n = lambda_.size();
  const Complex jw(0, w);
  const Eigen::MatrixXcd d = damping_.cast<Complex>(), g = gyroscopic_.cast<Complex>();
  Eigen::MatrixXcd a(2 * n, 2 * n);
  // Row 1: D(w) A + (B_k + j w B_c) conj(B);
  // row 2: conj(D(-w)) conj(B) + conj(B_k - j w B_c) A, conj(D(-w)) =
  // Lambda + conj(F_k) - w^2 + j w (D + conj(F_c)) - spin w G.
  a.topLeftCorner(n, n) = fk_ + jw * (d + fc_) + (spin * w) * g;
  a.topRightCorner(n, n) = bk_ + jw * bc_;
  a.bottomRightCorner(n, n) = fk_.conjugate() + jw * (d + fc_.conjugate()) - (spin * w) * g;
  a.bottomLeftCorner(n, n) = bk_.conjugate() + jw * bc_.conjugate();
  for (Eigen::Index i = 0; i < n; ++i) {
    a(i, i) += lambda_(i) - w * w;
    a(n + i, n + i) += lambda_(i) - w * w;
  }
  return a;
}

void DirectionalSystem::RollingPencil(double kappa, Eigen::MatrixXcd& k2, Eigen::MatrixXcd& c2,
                                      Eigen::MatrixXcd& m2) const {
  // At(-Omega, kappa Omega) with -Omega^2 = s^2, -j Omega = s.
  const Eigen::Index n = lambda_.size(), m = 2 * n;
  const Eigen::MatrixXcd d = damping_.cast<Complex>(), g = gyroscopic_.cast<Complex>();
  const Eigen::MatrixXcd identity = Eigen::MatrixXcd::Identity(n, n);
  k2.resize(m, m);
  c2.resize(m, m);
  m2 = Eigen::MatrixXcd::Zero(m, m);
  k2 << fk_, bk_, bk_.conjugate(), fk_.conjugate();
  k2.diagonal().head(n) += lambda_.cast<Complex>();
  k2.diagonal().tail(n) += lambda_.cast<Complex>();
  c2 << d + fc_, bc_, bc_.conjugate(), d + fc_.conjugate();
  m2.topLeftCorner(n, n) = identity + kappa * g;
  m2.bottomRightCorner(n, n) = identity - kappa * g;
}

}  // namespace studyrun::model
