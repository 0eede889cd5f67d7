#include "engine/analytic/receptance_matrix.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace studyrun::analytic {

namespace {

using Complex = std::complex<double>;

// Phi_i at every contact, one column per mode.
Eigen::MatrixXd ShapesAtContacts(const model::ModalRotor& rotor) {
  const auto n = static_cast<Eigen::Index>(rotor.contacts());
  const auto m = static_cast<Eigen::Index>(rotor.modes.size());
  Eigen::MatrixXd phi(n, m);
  for (Eigen::Index c = 0; c < n; ++c)
    for (Eigen::Index i = 0; i < m; ++i) phi(c, i) = rotor.ShapeAt(static_cast<size_t>(c), static_cast<size_t>(i));
  return phi;
}

}  // namespace

ReceptanceMatrix::ReceptanceMatrix(const model::ModalRotor& rotor, const std::vector<model::Stator>& stators, double kappa)
    : contacts_(rotor.contacts()) {
  if (stators.size() != contacts_) throw std::invalid_argument("ReceptanceMatrix: one stator per contact");
  for (const auto& s : stators) stators_.emplace_back(s);
  const Eigen::MatrixXd phi = ShapesAtContacts(rotor);
  const auto m = static_cast<Eigen::Index>(rotor.modes.size());
  if (rotor.Uncoupled()) {
    for (Eigen::Index i = 0; i < m; ++i) {
      const auto& mode = rotor.modes[static_cast<size_t>(i)];
      const double w = mode.natural_frequency;
      terms_.push_back({w * w, 2.0 * mode.damping_ratio * w, phi.col(i)});
    }
  } else {
    // Along rolling: Lambda psi = nu (I + kappa G) psi, psi^T (I + kappa G) psi = 1
    // (Receptance's constructor, with the shapes at every contact projected at once).
    Eigen::VectorXd lambda(m);
    Eigen::MatrixXd damping(m, m), gyroscopic(m, m);
    for (Eigen::Index i = 0; i < m; ++i) {
      lambda(i) = std::pow(rotor.modes[static_cast<size_t>(i)].natural_frequency, 2);
      for (Eigen::Index j = 0; j < m; ++j) {
        damping(i, j) = rotor.Damping(static_cast<size_t>(i), static_cast<size_t>(j));
        gyroscopic(i, j) = rotor.Gyroscopic(static_cast<size_t>(i), static_cast<size_t>(j));
      }
    }
    const Eigen::MatrixXd mass = Eigen::MatrixXd::Identity(m, m) + kappa * gyroscopic;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(lambda.asDiagonal().toDenseMatrix(), mass);
    const Eigen::MatrixXd& psi = solver.eigenvectors();
    const Eigen::VectorXd& nu = solver.eigenvalues();
    const Eigen::MatrixXd d = psi.transpose() * damping * psi;
    const Eigen::MatrixXd p = phi * psi;  // p(c, k) = psi_k^T Phi(b_c)
    const double scale = d.cwiseAbs().maxCoeff();
    std::vector<Eigen::Index> damped;
    for (Eigen::Index k = 0; k < m; ++k) {
      if (d.row(k).cwiseAbs().maxCoeff() <= 1e-13 * scale)
        terms_.push_back({nu(k), 0.0, p.col(k)});
      else
        damped.push_back(k);
    }
    bool diagonal = true;
    for (auto i : damped)
      for (auto j : damped)
        if (i != j && std::abs(d(i, j)) > 1e-12 * std::sqrt(d(i, i) * d(j, j))) diagonal = false;
    if (diagonal) {
      for (auto k : damped) terms_.push_back({nu(k), d(k, k), p.col(k)});
    } else {
      const auto b = static_cast<Eigen::Index>(damped.size());
      block_ = true;
      block_lambda_.resize(b);
      block_damping_.resize(b, b);
      block_shapes_.resize(b, static_cast<Eigen::Index>(contacts_));
      for (Eigen::Index i = 0; i < b; ++i) {
        const Eigen::Index di = damped[static_cast<size_t>(i)];
        block_lambda_(i) = nu(di);
        block_shapes_.row(i) = p.col(di).transpose();
        for (Eigen::Index j = 0; j < b; ++j) block_damping_(i, j) = d(di, damped[static_cast<size_t>(j)]);
      }
    }
  }
  for (const auto& t : terms_)
    if (t.two_zeta_w == 0 && t.shape.squaredNorm() > 0) poles_.push_back(t.w2);
  for (const auto& s : stators_)
    for (const auto& t : s.terms())
      if (t.two_zeta_w == 0) poles_.push_back(t.w2);
  // Resonances and damping: those of each contact seen alone.
  for (size_t c = 0; c < contacts_; ++c) {
    const Receptance one(model::AtContact(rotor, c), stators[c], kappa);
    damped_ = damped_ || one.IsDamped();
    for (const auto& r : one.Resonances())
      if (std::none_of(resonances_.begin(), resonances_.end(), [&](const Receptance::Resonance& q) {
            return q.frequency == r.frequency && q.damping_ratio == r.damping_ratio;
          }))
        resonances_.push_back(r);
  }
  std::sort(resonances_.begin(), resonances_.end(),
            [](const Receptance::Resonance& a, const Receptance::Resonance& b) { return a.frequency < b.frequency; });
}

Eigen::MatrixXcd ReceptanceMatrix::Backward(double omega) const {
  const auto n = static_cast<Eigen::Index>(contacts_);
  const double o2 = omega * omega;
  Eigen::MatrixXcd s = Eigen::MatrixXcd::Zero(n, n);
  // w = -Omega: residue / (omega_i^2 - Omega^2 - j 2 zeta_i omega_i Omega).
  for (const auto& t : terms_) s += (t.shape * t.shape.transpose()).cast<Complex>() / Complex(t.w2 - o2, -t.two_zeta_w * omega);
  for (Eigen::Index c = 0; c < n; ++c) s(c, c) += stators_[static_cast<size_t>(c)].At(-omega);
  if (block_) {
    // (nu - Omega^2 - j Omega D) X = Phi, alpha = Phi^T X.
    Eigen::MatrixXcd a = Complex(0, -omega) * block_damping_.cast<Complex>();
    for (Eigen::Index i = 0; i < block_lambda_.size(); ++i) a(i, i) += block_lambda_(i) - o2;
    s += block_shapes_.transpose().cast<Complex>() * a.partialPivLu().solve(block_shapes_.cast<Complex>());
  }
  return s;
}

Eigen::MatrixXcd ReceptanceMatrix::BackwardPoleFree(double omega) const {
  if (poles_.empty()) return Backward(omega);
  const auto n = static_cast<Eigen::Index>(contacts_);
  const double o2 = omega * omega;
  std::vector<double> d(poles_.size());
  double weight = 1;
  for (size_t p = 0; p < poles_.size(); ++p) {
    d[p] = (poles_[p] - o2) / (poles_[p] + o2);
    weight *= d[p] * d[p];
  }
  // prod_{q != p} d_q^2, without dividing by a d_p that may be 0.
  auto weight_without = [&](size_t p) {
    double w = 1;
    for (size_t q = 0; q < d.size(); ++q)
      if (q != p) w *= d[q] * d[q];
    return w;
  };
  Eigen::MatrixXcd s = Eigen::MatrixXcd::Zero(n, n);
  size_t pole = 0;
  for (const auto& t : terms_) {
    if (!(t.shape.squaredNorm() > 0)) continue;
    const Eigen::MatrixXd residue = t.shape * t.shape.transpose();
    if (t.two_zeta_w == 0) {  // residue / (omega_p^2 - Omega^2) times d_p^2
      s += (residue * (d[pole] / (t.w2 + o2) * weight_without(pole))).cast<Complex>();
      ++pole;
    } else {
      s += residue.cast<Complex>() * (weight / Complex(t.w2 - o2, -t.two_zeta_w * omega));
    }
  }
  for (Eigen::Index c = 0; c < n; ++c) {
    const StatorReceptance& beta = stators_[static_cast<size_t>(c)];
    Complex sum = 0;
    for (const auto& t : beta.terms()) {
      if (t.two_zeta_w == 0) {
        sum += t.residue * d[pole] / (t.w2 + o2) * weight_without(pole);
        ++pole;
      } else {
        sum += weight * (t.residue / Complex(t.w2 - o2, -t.two_zeta_w * omega));
      }
    }
    s(c, c) += sum + weight * beta.Rest(-omega);
  }
  if (block_) {
    Eigen::MatrixXcd a = Complex(0, -omega) * block_damping_.cast<Complex>();
    for (Eigen::Index i = 0; i < block_lambda_.size(); ++i) a(i, i) += block_lambda_(i) - o2;
    s += weight * (block_shapes_.transpose().cast<Complex>() * a.partialPivLu().solve(block_shapes_.cast<Complex>()));
  }
  return s;
}

}  // namespace studyrun::analytic
