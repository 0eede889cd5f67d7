#include "engine/analytic/receptance.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "engine/common/units.h"
#include "engine/model/whirl_modes.h"

namespace studyrun::analytic {

// Modal matrices of a coupled rotor: the originals (Rotor(w)) or the damped
// block that stays coupled along rolling (CoupledBlock).
struct Receptance::Coupled {
  Eigen::VectorXd lambda;  // omega^2 per mode (diagonal stiffness)
  Eigen::MatrixXd damping, gyroscopic;
  Eigen::VectorXd phi_b, phi_u;
};

namespace {

// The block's resonances along rolling, damped: the forward whirl modes (one
// per mode at zero spin) of the modal system with diagonal stiffness lambda
// and full damping D (model::WhirlModes).
std::vector<Receptance::Resonance> DampedResonances(const Eigen::VectorXd& lambda, const Eigen::MatrixXd& damping) {
  model::ModalRotor block;
  const auto n = static_cast<size_t>(lambda.size());
  for (size_t i = 0; i < n; ++i) block.modes.push_back({std::sqrt(lambda(static_cast<Eigen::Index>(i))), 0, 0, 0});
  block.damping_coupling.resize(n * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      block.damping_coupling[i * n + j] = damping(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  std::vector<Receptance::Resonance> out;
  for (const auto& mode : model::WhirlModes(block, 0, static_cast<int>(n)))
    if (mode.forward) out.push_back({kTwoPi * mode.frequency_hz, mode.damping_ratio});
  return out;
}

}  // namespace

Receptance::Receptance(const model::ModalRotor& rotor, const model::Stator& stator, double kappa)
    : stator_(stator),
      point_mass_stator_(stator_.description().lumped),
      point_mass_{stator_.description().mass, stator_.description().stiffness, stator_.description().damping} {
  terms_.reserve(rotor.modes.size());
  kappa_ = kappa;
  if (rotor.Anisotropic()) {
    directional_ = std::make_shared<const DirectionalReceptance>(rotor, kappa);
    for (const auto& r : directional_->RollingResonances()) block_resonances_.push_back({r.frequency, r.damping_ratio});
  } else if (rotor.Uncoupled()) {
    for (const auto& m : rotor.modes) {
      const double w = m.natural_frequency;
      terms_.push_back({w * w, 2.0 * m.damping_ratio * w, m.shape_at_contact * m.shape_at_contact,
                        m.shape_at_contact * m.shape_at_imbalance, w, m.damping_ratio});
    }
  } else {
    const auto n = static_cast<Eigen::Index>(rotor.modes.size());
    auto original = std::make_shared<Coupled>();
    original->lambda.resize(n);
    original->phi_b.resize(n);
    original->phi_u.resize(n);
    original->damping.resize(n, n);
    original->gyroscopic.resize(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto& m = rotor.modes[static_cast<size_t>(i)];
      original->lambda(i) = m.natural_frequency * m.natural_frequency;
      original->phi_b(i) = m.shape_at_contact;
      original->phi_u(i) = m.shape_at_imbalance;
      for (Eigen::Index j = 0; j < n; ++j) {
        original->damping(i, j) = rotor.Damping(static_cast<size_t>(i), static_cast<size_t>(j));
        original->gyroscopic(i, j) = rotor.Gyroscopic(static_cast<size_t>(i), static_cast<size_t>(j));
      }
    }
    coupled_ = original;
    // Along rolling: Lambda psi = nu (I + kappa G) psi, psi^T (I + kappa G) psi = 1.
    const Eigen::MatrixXd mass = Eigen::MatrixXd::Identity(n, n) + kappa * original->gyroscopic;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(original->lambda.asDiagonal().toDenseMatrix(), mass);
    const Eigen::MatrixXd& psi = solver.eigenvectors();
    const Eigen::VectorXd& nu = solver.eigenvalues();
    const Eigen::MatrixXd d = psi.transpose() * original->damping * psi;
    const Eigen::VectorXd pb = psi.transpose() * original->phi_b, pu = psi.transpose() * original->phi_u;
    // Modes with no damping row stay independent undamped terms; the others
    // are independent too when D is diagonal in this basis, else one block.
    const double scale = d.cwiseAbs().maxCoeff();
    std::vector<Eigen::Index> damped;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (d.row(k).cwiseAbs().maxCoeff() <= 1e-13 * scale) {
        terms_.push_back({nu(k), 0.0, pb(k) * pb(k), pb(k) * pu(k), std::sqrt(nu(k)), 0.0});
      } else {
        damped.push_back(k);
      }
    }
    bool diagonal = true;
    for (auto i : damped)
      for (auto j : damped)
        if (i != j && std::abs(d(i, j)) > 1e-12 * std::sqrt(d(i, i) * d(j, j))) diagonal = false;
    if (diagonal) {
      for (auto k : damped) {
        const double w = std::sqrt(nu(k));
        terms_.push_back({nu(k), d(k, k), pb(k) * pb(k), pb(k) * pu(k), w, d(k, k) / (2 * w)});
      }
    } else {
      auto block = std::make_shared<Coupled>();
      const auto m = static_cast<Eigen::Index>(damped.size());
      block->lambda.resize(m);
      block->phi_b.resize(m);
      block->phi_u.resize(m);
      block->damping.resize(m, m);
      for (Eigen::Index i = 0; i < m; ++i) {
        block->lambda(i) = nu(damped[static_cast<size_t>(i)]);
        block->phi_b(i) = pb(damped[static_cast<size_t>(i)]);
        block->phi_u(i) = pu(damped[static_cast<size_t>(i)]);
        for (Eigen::Index j = 0; j < m; ++j) block->damping(i, j) = d(damped[static_cast<size_t>(i)], damped[static_cast<size_t>(j)]);
      }
      block_resonances_ = DampedResonances(block->lambda, block->damping);
      coupled_block_ = block;
    }
  }
  for (const auto& t : terms_)
    if (t.two_zeta_w == 0 && t.residue > 0) poles_.push_back(t.w2);
  for (const auto& t : stator_.terms())
    if (t.two_zeta_w == 0) poles_.push_back(t.w2);
}

double Receptance::PoleWeight(double omega) const {
  double weight = 1;
  for (double p : poles_) {
    const double d = (p - omega * omega) / (p + omega * omega);
    weight *= d * d;
  }
  return weight;
}

// Modes outer, samples inner: each sample's sums are built in mode order,
// exactly as Rotor() and Stator() do one sample at a time.
__attribute__((target_clones("avx2", "default"))) void Receptance::BackwardPoleFree(const double* omega, size_t n,
                                                                                   double* re, double* im) const {
  if (!poles_.empty() || coupled_block_ || directional_ || !point_mass_stator_) {
    for (size_t i = 0; i < n; ++i) {
      const Complex v = BackwardPoleFree(omega[i]);
      re[i] = v.real();
      im[i] = v.imag();
    }
    return;
  }
  for (size_t i = 0; i < n; ++i) re[i] = im[i] = 0;
  for (const auto& t : terms_) {
    for (size_t i = 0; i < n; ++i) {
      const double w = -omega[i];
      const double a = t.w2 - w * w;
      const double c = t.two_zeta_w * w;
      const double scale = t.residue / (a * a + c * c);
      re[i] += a * scale;
      im[i] -= c * scale;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const double w = -omega[i];
    const double a = point_mass_.stiffness - point_mass_.mass * w * w;
    const double c = point_mass_.damping * w;
    const double d = a * a + c * c;
    re[i] += a / d;
    im[i] += -c / d;
  }
}

Complex Receptance::BackwardPoleFreeWithPoles(double omega) const {
  const double o2 = omega * omega;
  thread_local std::vector<double> d;
  d.resize(poles_.size());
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
  Complex sum = 0;
  size_t pole = 0;
  for (const auto& t : terms_) {
    if (t.residue == 0) continue;
    if (t.two_zeta_w == 0) {  // residue / (omega_p^2 - Omega^2) times d_p^2
      sum += t.residue * d[pole] / (t.w2 + o2) * weight_without(pole);
      ++pole;
    } else {
      sum += weight * (t.residue / Complex(t.w2 - o2, -t.two_zeta_w * omega));
    }
  }
  // The stator: its undamped modes as poles (residue / (omega_p^2 - Omega^2)
  // times d_p^2, the same as the rotor's), the rest weighted.
  for (const auto& t : stator_.terms()) {
    if (t.two_zeta_w == 0) {
      sum += t.residue * d[pole] / (t.w2 + o2) * weight_without(pole);
      ++pole;
    } else {
      sum += weight * (t.residue / Complex(t.w2 - o2, -t.two_zeta_w * omega));
    }
  }
  sum += weight * stator_.Rest(-omega);
  if (coupled_block_) sum += weight * CoupledBlock(omega);
  if (directional_) sum += weight * directional_->Rolling(omega).direct;
  return sum;
}

Complex Receptance::RotorCross(double w) const {
  if (directional_) return directional_->At(w, w, /*from_imbalance=*/true).direct;
  if (coupled_) return SynchronousSolve(w, true);
  Complex sum = 0;
  for (const auto& t : terms_) sum += t.cross / Complex(t.w2 - w * w, t.two_zeta_w * w);
  return sum;
}

Complex Receptance::SynchronousSolve(double w, bool cross) const {
  const Coupled& c = *coupled_;
  const Eigen::MatrixXcd a = (c.lambda.array() - w * w).matrix().asDiagonal().toDenseMatrix().cast<Complex>() +
                             Complex(0, w) * c.damping.cast<Complex>() + Complex(w * w, 0) * c.gyroscopic.cast<Complex>();
  const Eigen::VectorXcd x = a.partialPivLu().solve((cross ? c.phi_u : c.phi_b).cast<Complex>());
  return c.phi_b.cast<Complex>().dot(x);  // dot conjugates its first argument: Phi_b is real
}

Complex Receptance::CoupledBlock(double omega) const {
  // (nu - Omega^2 - j Omega D) x = Phi_b, alpha = Phi_b^T x.
  const Coupled& c = *coupled_block_;
  const Eigen::Index m = c.lambda.size();
  Eigen::MatrixXcd a = Complex(0, -omega) * c.damping.cast<Complex>();
  for (Eigen::Index i = 0; i < m; ++i) a(i, i) += c.lambda(i) - omega * omega;
  const Eigen::VectorXcd x = a.partialPivLu().solve(c.phi_b.cast<Complex>());
  return c.phi_b.cast<Complex>().dot(x);
}

std::vector<Receptance::Resonance> Receptance::Resonances() const {
  std::vector<Resonance> out;
  for (const auto& t : terms_)
    if (t.residue > 0) out.push_back({t.w, t.zeta});
  out.insert(out.end(), block_resonances_.begin(), block_resonances_.end());
  for (const auto& r : stator_.resonances()) out.push_back({r.frequency, r.damping_ratio});
  return out;
}

bool Receptance::IsDamped() const {
  if (stator_.damped()) return true;
  if (directional_) return true;  // every mode damped (DirectionalReceptance)
  if (coupled_block_ && coupled_block_->phi_b.squaredNorm() > 0) return true;
  for (const auto& t : terms_)
    if (t.zeta > 0 && t.residue > 0) return true;
  return false;
}

}  // namespace studyrun::analytic
