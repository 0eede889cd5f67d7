#include "engine/model/two_plane.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <fmt/format.h>
#include <stdexcept>

#include "engine/common/units.h"
#include "engine/model/bearing_coefficients.h"

namespace studyrun::model {

namespace {

// The rotor without its supports' coefficients (their locations, and so the
// mesh, kept): the shaft and the disks alone.
FiniteElementRotor WithoutSupports(FiniteElementRotor rotor) {
  for (auto* list : {&rotor.bearings, &rotor.seals})
    for (auto& b : *list) b = Bearing{b.location};
  return rotor;
}

}  // namespace

TwoPlaneMatrices AssembleTwoPlane(const FiniteElementRotor& rotor, std::optional<double> speed_rpm) {
  const FeMatrices one = Assemble(WithoutSupports(rotor));
  TwoPlaneMatrices out;
  out.mesh = one.mesh;
  const int n = one.dofs(), dofs = 2 * n;
  out.mass = out.damping = out.stiffness = out.gyroscopic = Eigen::MatrixXd::Zero(dofs, dofs);
  // One-plane dof a = 2 i + r (r = 0 displacement, 1 slope) is 4 i + r in
  // the x-z plane and 4 i + 2 + r in the y-z plane.
  auto x = [](int a) { return 2 * a - a % 2; };
  auto y = [&](int a) { return x(a) + 2; };
  for (int a = 0; a < n; ++a)
    for (int b = std::max(0, a - BandMatrix::kHalfBandwidth); b <= std::min(n - 1, a + BandMatrix::kHalfBandwidth); ++b) {
      out.mass(x(a), x(b)) = out.mass(y(a), y(b)) = one.mass(a, b);
      out.stiffness(x(a), x(b)) = out.stiffness(y(a), y(b)) = one.stiffness(a, b);
      // Re and Im of -j Omega G1 (x' + j y'): +Omega G1 y' in x, -Omega G1 x' in y.
      out.gyroscopic(x(a), y(b)) = one.gyroscopic(a, b);
      out.gyroscopic(y(a), x(b)) = -one.gyroscopic(a, b);
    }
  // Each pedestal adds its x and y after the nodes' dofs.
  int pedestals = 0;
  for (const auto& b : rotor.bearings) pedestals += b.HasPedestal() ? 1 : 0;
  if (pedestals > 0) {
    const int total = dofs + 2 * pedestals;
    for (Eigen::MatrixXd* m : {&out.mass, &out.damping, &out.stiffness, &out.gyroscopic}) m->conservativeResizeLike(Eigen::MatrixXd::Zero(total, total));
  }
  int next_pedestal = dofs;
  for (const auto* list : {&rotor.bearings, &rotor.seals})
    for (const auto& b : *list) {
      const SupportCoefficients s = speed_rpm ? CoefficientsAt(b, *speed_rpm) : Coefficients(b);
      const int node = out.mesh.NodeAt(b.location);
      const int d[2] = {TwoPlaneDof(node, 0), TwoPlaneDof(node, 2)};
      const bool pedestal = b.HasPedestal();
      const int p[2] = {next_pedestal, next_pedestal + 1};
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          out.stiffness(d[i], d[j]) += s.k(i, j);
          out.damping(d[i], d[j]) += s.c(i, j);
          if (!pedestal) continue;
          // The bearing acts on u_shaft - u_pedestal.
          out.stiffness(d[i], p[j]) -= s.k(i, j);
          out.stiffness(p[i], d[j]) -= s.k(i, j);
          out.stiffness(p[i], p[j]) += s.k(i, j);
          out.damping(d[i], p[j]) -= s.c(i, j);
          out.damping(p[i], d[j]) -= s.c(i, j);
          out.damping(p[i], p[j]) += s.c(i, j);
        }
      if (!pedestal) continue;
      for (int i = 0; i < 2; ++i) {
        out.mass(p[i], p[i]) = b.pedestal_mass;
        out.stiffness(p[i], p[i]) += b.pedestal_stiffness;
        out.damping(p[i], p[i]) += b.pedestal_damping;
      }
      next_pedestal += 2;
    }
  return out;
}

TwoPlaneRotor::TwoPlaneRotor(const FiniteElementRotor& rotor) {
  const ModalBasis basis = SolveModalBasis(rotor, /*all_modes=*/true);
  const Eigen::MatrixXd& phi = basis.shapes;
  const auto m = static_cast<Eigen::Index>(basis.lambda.size());
  omega_ = basis.lambda.cwiseSqrt();
  own_damping_.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const size_t zeta = std::min(static_cast<size_t>(i), rotor.damping_ratio.size() - 1);
    own_damping_(i) = 2 * rotor.damping_ratio[zeta] * omega_(i);
  }
  gyroscopic_ = Eigen::MatrixXd::Zero(m, m);
  if (rotor.gyroscopic) {
    const Eigen::MatrixXd g = phi.transpose() * basis.fe.gyroscopic.TimesColumns(phi);
    gyroscopic_ = 0.5 * (g + g.transpose());
  }
  const auto nodes = static_cast<Eigen::Index>(basis.fe.mesh.nodes.size());
  displacement_.resize(nodes, m);
  for (Eigen::Index i = 0; i < nodes; ++i) displacement_.row(i) = phi.row(2 * i);
  // The state: each plane's modal coordinates, then each pedestal's x and y.
  Eigen::Index pedestals = 0;
  for (const auto& b : rotor.bearings) pedestals += b.HasPedestal() ? 1 : 0;
  const Eigen::Index n = 2 * m + 2 * pedestals;
  mass_ = Eigen::VectorXd::Ones(n);
  base_ = Eigen::VectorXd::Zero(n);
  base_ << basis.lambda, basis.lambda, Eigen::VectorXd::Zero(2 * pedestals);
  // Each support's force acts at its node's displacement: in the modal
  // coordinates of plane a on plane b it is coefficient_ab phi_u phi_u^T. The
  // basis already holds the mean direct stiffness (kxx + kyy) / 2 (of a
  // table's first row). Constant supports are summed once; a table's share
  // is added at each speed. A pedestal's own spring, damper and mass are
  // constant.
  stiffness_ = damping_ = Eigen::MatrixXd::Zero(n, n);
  Eigen::Index next_pedestal = 2 * m;
  for (const auto* list : {&rotor.bearings, &rotor.seals})
    for (const auto& b : *list) {
      Support support{b, displacement_.row(basis.fe.mesh.NodeAt(b.location)).transpose(),
                      Coefficients(b).MeanStiffness()};
      if (b.HasPedestal()) {
        support.pedestal = static_cast<int>(next_pedestal);
        for (Eigen::Index i = next_pedestal; i < next_pedestal + 2; ++i) {
          mass_(i) = b.pedestal_mass;
          stiffness_(i, i) += b.pedestal_stiffness;
          damping_(i, i) += b.pedestal_damping;
        }
        next_pedestal += 2;
      }
      if (list == &rotor.bearings) bearings_.push_back(support);
      if (b.table)
        tabulated_.push_back(std::move(support));
      else
        Add(support, Coefficients(b), stiffness_, damping_);
    }
}

void TwoPlaneRotor::Add(const Support& s, const SupportCoefficients& c, Eigen::MatrixXd& stiffness,
                        Eigen::MatrixXd& damping) const {
  const Eigen::Index m = omega_.size();
  const Eigen::MatrixXd outer = s.shape * s.shape.transpose();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      stiffness.block(i * m, j * m, m, m) += (c.k(i, j) - (i == j ? s.basis_stiffness : 0.0)) * outer;
      damping.block(i * m, j * m, m, m) += c.c(i, j) * outer;
      if (s.pedestal < 0) continue;
      // The bearing acts on u_shaft - u_pedestal: its pedestal's rows and columns.
      const Eigen::Index pi = s.pedestal + i, pj = s.pedestal + j;
      stiffness.block(i * m, pj, m, 1) -= c.k(i, j) * s.shape;
      stiffness.block(pi, j * m, 1, m) -= c.k(i, j) * s.shape.transpose();
      stiffness(pi, pj) += c.k(i, j);
      damping.block(i * m, pj, m, 1) -= c.c(i, j) * s.shape;
      damping.block(pi, j * m, 1, m) -= c.c(i, j) * s.shape.transpose();
      damping(pi, pj) += c.c(i, j);
    }
}

void TwoPlaneRotor::AtSpeed(double spin, Eigen::MatrixXd& stiffness, Eigen::MatrixXd& damping) const {
  stiffness = stiffness_;
  damping = damping_;
  for (const auto& s : tabulated_) Add(s, CoefficientsAt(s.record, spin * 60 / kTwoPi), stiffness, damping);
  const Eigen::Index m = omega_.size();
  damping.diagonal().head(m) += own_damping_;
  damping.diagonal().segment(m, m) += own_damping_;
}

std::vector<TwoPlaneMode> TwoPlaneRotor::WhirlModes(double spin, int count, bool vectors) const {
  const Eigen::Index m = omega_.size(), n = dofs();
  // First-order form in balanced coordinates (W q, q'), W the diagonal of
  // each coordinate's own frequency (omega_i for a modal one, as the
  // one-plane solve, whirl_modes.cc; sqrt(k/m_p) of its pedestal's diagonal):
  //   x' = [0 W; -M^-1 (B + dK) W^-1, -M^-1 (C + Omega G)] x,  B = diag(omega^2, 0).
  Eigen::MatrixXd stiffness, damping;
  AtSpeed(spin, stiffness, damping);
  Eigen::VectorXd w(n);
  for (Eigen::Index i = 0; i < n; ++i) w(i) = i < 2 * m ? omega_(i % m) : std::sqrt(std::max(stiffness(i, i), 1e-300) / mass_(i));
  const Eigen::VectorXd inverse_mass = mass_.cwiseInverse();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n) = w.asDiagonal();
  a.bottomLeftCorner(n, n) = -(inverse_mass.asDiagonal() * stiffness * w.cwiseInverse().asDiagonal());
  a.bottomLeftCorner(n, n).diagonal().head(2 * m) -= w.head(2 * m);  // B W^-1 = W on the modal coordinates
  Eigen::MatrixXd d = -damping;
  d.topLeftCorner(m, m + m).rightCols(m) -= spin * gyroscopic_;
  d.block(m, 0, m, m) += spin * gyroscopic_;
  a.bottomRightCorner(n, n) = inverse_mass.asDiagonal() * d;
  Eigen::EigenSolver<Eigen::MatrixXd> solver(a, /*computeEigenvectors=*/true);
  std::vector<TwoPlaneMode> by[3];
  const std::complex<double> j(0, 1);
  for (Eigen::Index k = 0; k < 2 * n; ++k) {
    const std::complex<double> s = solver.eigenvalues()(k);
    if (s.imag() <= 1e-9 * std::abs(s)) continue;  // overdamped, or the conjugate of a kept one
    // The orbit of every node, x = Re(X e^{j w t}), y = Re(Y e^{j w t}):
    // Z = x + j y = (X + j Y)/2 e^{j w t} + conj((X - j Y)/2) e^{-j w t}, a
    // forward circle of radius |X + j Y|/2 and a backward one of |X - j Y|/2.
    // A node whose two radii differ by less than 1e-6 of the largest orbit
    // (a line orbit, or no motion) tells no direction.
    const Eigen::VectorXcd v = solver.eigenvectors().col(k);
    const Eigen::VectorXcd q = v.head(n).cwiseQuotient(w.cast<std::complex<double>>());
    const Eigen::VectorXcd xs = displacement_.cast<std::complex<double>>() * q.head(m);
    const Eigen::VectorXcd ys = displacement_.cast<std::complex<double>>() * q.segment(m, m);
    double largest = 0;
    for (Eigen::Index i = 0; i < xs.size(); ++i)
      largest = std::max(largest, std::abs(xs(i) + j * ys(i)) + std::abs(xs(i) - j * ys(i)));
    bool forward = false, backward = false;
    for (Eigen::Index i = 0; i < xs.size(); ++i) {
      const double difference = std::abs(xs(i) + j * ys(i)) - std::abs(xs(i) - j * ys(i));
      if (difference > 1e-6 * largest) forward = true;
      if (difference < -1e-6 * largest) backward = true;
    }
    const Whirl whirl = forward && backward ? Whirl::kMixed : backward ? Whirl::kBackward : Whirl::kForward;
    TwoPlaneMode mode{s.imag() / kTwoPi, -s.real() / std::abs(s), -kTwoPi * s.real() / s.imag(), whirl};
    if (vectors) mode.x = xs, mode.y = ys;
    by[static_cast<int>(whirl)].push_back(std::move(mode));
  }
  std::vector<TwoPlaneMode> out;
  const auto keep = static_cast<size_t>(std::max(count, 0));
  for (auto& list : by) {
    std::sort(list.begin(), list.end(),
              [](const TwoPlaneMode& x, const TwoPlaneMode& y) { return x.frequency_hz < y.frequency_hz; });
    if (list.size() > keep) list.resize(keep);
    out.insert(out.end(), list.begin(), list.end());
  }
  return out;
}

Eigen::VectorXcd TwoPlaneRotor::SynchronousResponse(double spin, const Eigen::VectorXcd& modal_force) const {
  const Eigen::Index m = omega_.size(), n = dofs();
  Eigen::MatrixXd stiffness, damping;
  AtSpeed(spin, stiffness, damping);
  // C + w G: the gyroscopic moments couple the planes, +w G y' in x, -w G x' in y.
  damping.block(0, m, m, m) += spin * gyroscopic_;
  damping.block(m, 0, m, m) -= spin * gyroscopic_;
  Eigen::MatrixXcd a = stiffness.cast<std::complex<double>>() + std::complex<double>(0, spin) * damping.cast<std::complex<double>>();
  a.diagonal() += (base_ - spin * spin * mass_).cast<std::complex<double>>();
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n);
  f.head(2 * m) = modal_force;
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu = a.partialPivLu();
  const Eigen::VectorXcd q = lu.solve(f);
  if (!(lu.rcond() > 1e-12) || !q.allFinite())
    throw std::runtime_error(fmt::format(
        "analyses.unbalance: at {:g} rpm the steady response is unbounded or not a number (an undamped resonance, or a "
        "speed or unbalance out of range): add damping to the rotor or its bearings, or leave that speed out",
        spin * 60 / kTwoPi));
  return q;
}

std::pair<std::complex<double>, std::complex<double>> TwoPlaneRotor::NodeOf(const Eigen::VectorXcd& q, int node) const {
  const Eigen::Index m = omega_.size();
  const Eigen::RowVectorXcd row = displacement_.row(node).cast<std::complex<double>>();
  return {(row * q.head(m)).value(), (row * q.segment(m, m)).value()};
}

std::pair<std::complex<double>, std::complex<double>> TwoPlaneRotor::BearingLoad(const Eigen::VectorXcd& q, size_t bearing,
                                                                                  double spin) const {
  const Support& s = bearings_[bearing];
  const Eigen::Index m = omega_.size();
  const Eigen::RowVectorXcd row = s.shape.transpose().cast<std::complex<double>>();
  std::complex<double> u[2] = {(row * q.head(m)).value(), (row * q.segment(m, m)).value()};
  if (s.pedestal >= 0) u[0] -= q(s.pedestal), u[1] -= q(s.pedestal + 1);
  const SupportCoefficients c = CoefficientsAt(s.record, spin * 60 / kTwoPi);
  std::complex<double> f[2];
  for (int i = 0; i < 2; ++i)
    f[i] = (c.k(i, 0) + std::complex<double>(0, spin) * c.c(i, 0)) * u[0] + (c.k(i, 1) + std::complex<double>(0, spin) * c.c(i, 1)) * u[1];
  return {f[0], f[1]};
}

}  // namespace studyrun::model
