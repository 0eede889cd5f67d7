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
      terms_.push_back({w * w, 2.0 * mode.damping_ratio * w, phi.col(i) * phi.col(i).transpose(), phi.col(i)});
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
        terms_.push_back({nu(k), 0.0, p.col(k) * p.col(k).transpose(), p.col(k)});
      else
        damped.push_back(k);
    }
    bool diagonal = true;
    for (auto i : damped)
      for (auto j : damped)
        if (i != j && std::abs(d(i, j)) > 1e-12 * std::sqrt(d(i, i) * d(j, j))) diagonal = false;
    if (diagonal) {
      for (auto k : damped) terms_.push_back({nu(k), d(k, k), p.col(k) * p.col(k).transpose(), p.col(k)});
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
  // A mode no contact sees is left out: its shapes there are zero, or
  // rounding of zero (a node, sin(k pi) ~ 1e-16): below 1e-12 of the largest
  // shape it adds nothing to S that a double holds, but as an undamped pole
  // it would put a spurious double zero into the pole-free forms.
  double largest = 0;
  for (const auto& t : terms_) largest = std::max(largest, t.shape.cwiseAbs().maxCoeff());
  terms_.erase(std::remove_if(terms_.begin(), terms_.end(),
                              [&](const Term& t) { return !(t.shape.cwiseAbs().maxCoeff() > 1e-12 * largest); }),
               terms_.end());
  for (const auto& t : terms_)
    if (t.two_zeta_w == 0) poles_.push_back(t.w2);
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
  Eigen::MatrixXcd s;
  Backward(omega, s);
  return s;
}

void ReceptanceMatrix::Backward(double omega, Eigen::MatrixXcd& s) const {
  const auto n = static_cast<Eigen::Index>(contacts_);
  const double o2 = omega * omega;
  s.setZero(n, n);
  Complex* out = s.data();
  const Eigen::Index entries = n * n;
  for (const auto& t : terms_) {
    // 1 / (a + j c) = (a - j c) / (a^2 + c^2), w = -Omega (no library complex division).
    const double a = t.w2 - o2, c = -t.two_zeta_w * omega, scale = 1 / (a * a + c * c);
    const Complex q(a * scale, -c * scale);
    const double* r = t.residue.data();
    for (Eigen::Index i = 0; i < entries; ++i) out[i] += r[i] * q;
  }
  for (Eigen::Index c = 0; c < n; ++c) {
    const StatorReceptance& beta = stators_[static_cast<size_t>(c)];
    const model::StatorDescription& lumped = beta.description();
    if (lumped.lumped) {  // Eq. (7) at w = -Omega: 1 / (k_s - m_s Omega^2 - j c_s Omega), inline
      const double a = lumped.stiffness - lumped.mass * o2, b = -lumped.damping * omega, q = 1 / (a * a + b * b);
      s(c, c) += Complex(a * q, -b * q);
    } else {
      s(c, c) += beta.At(-omega);
    }
  }
  if (block_) {
    // (nu - Omega^2 - j Omega D) X = Phi, alpha = Phi^T X.
    Eigen::MatrixXcd a = Complex(0, -omega) * block_damping_.cast<Complex>();
    for (Eigen::Index i = 0; i < block_lambda_.size(); ++i) a(i, i) += block_lambda_(i) - o2;
    s += block_shapes_.transpose().cast<Complex>() * a.partialPivLu().solve(block_shapes_.cast<Complex>());
  }
}

void ReceptanceMatrix::Bordered(double omega, Eigen::MatrixXcd& b) const {
  const auto n = static_cast<Eigen::Index>(contacts_);
  const double o2 = omega * omega;
  // Only the poles near Omega are borders; a farther one, |delta_p| >=
  // kBorderBand omega_p^2, is summed into R (residue / delta_p, at most
  // 1 / kBorderBand times its static value: nothing is lost), which keeps B
  // small. P_k = |det B|^2 e_k conj(F_k) (contact_families.cc) keeps its
  // signs whatever the choice: F does not change, det B by a real factor.
  constexpr double kBorderBand = 0.25;
  auto near = [&](double w2) { return std::abs(w2 - o2) < kBorderBand * w2; };
  Eigen::Index m = 0;
  for (double p : poles_) m += near(p) ? 1 : 0;
  b.setZero(n + m, n + m);
  // One undamped term as border j: column c Phi, row c Phi^T, corner -c^2 delta.
  Eigen::Index j = n;
  auto border = [&](double w2, const Eigen::VectorXd& shape) {
    const double c = 1 / std::sqrt(w2);
    for (Eigen::Index k = 0; k < n; ++k) b(k, j) = b(j, k) = c * shape(k);
    b(j, j) = -(w2 - o2) / w2;
    ++j;
  };
  // R: the damped terms and the far undamped ones (w = -Omega).
  for (const auto& t : terms_) {
    if (t.two_zeta_w == 0 && near(t.w2)) {
      border(t.w2, t.shape);
      continue;
    }
    const double a = t.w2 - o2, c = -t.two_zeta_w * omega, scale = 1 / (a * a + c * c);
    const Complex q(a * scale, -c * scale);
    for (Eigen::Index l = 0; l < n; ++l)
      for (Eigen::Index k = 0; k < n; ++k) b(k, l) += t.residue(k, l) * q;
  }
  for (Eigen::Index c = 0; c < n; ++c) {
    const StatorReceptance& beta = stators_[static_cast<size_t>(c)];
    Complex sum = beta.Rest(-omega);
    for (const auto& t : beta.terms()) {
      if (t.two_zeta_w == 0 && near(t.w2)) {
        Eigen::VectorXd unit = Eigen::VectorXd::Zero(n);
        unit(c) = std::sqrt(t.residue);
        border(t.w2, unit);
      } else {
        sum += t.residue / Complex(t.w2 - o2, -t.two_zeta_w * omega);
      }
    }
    b(c, c) += sum;
  }
  if (block_) {
    Eigen::MatrixXcd a = Complex(0, -omega) * block_damping_.cast<Complex>();
    for (Eigen::Index i = 0; i < block_lambda_.size(); ++i) a(i, i) += block_lambda_(i) - o2;
    b.topLeftCorner(n, n) += block_shapes_.transpose().cast<Complex>() * a.partialPivLu().solve(block_shapes_.cast<Complex>());
  }
}

}  // namespace studyrun::analytic
