#include "engine/model/two_plane.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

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
  for (const auto* list : {&rotor.bearings, &rotor.seals})
    for (const auto& b : *list) {
      const SupportCoefficients s = speed_rpm ? CoefficientsAt(b, *speed_rpm) : Coefficients(b);
      const int node = out.mesh.NodeAt(b.location);
      const int d[2] = {TwoPlaneDof(node, 0), TwoPlaneDof(node, 2)};
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          out.stiffness(d[i], d[j]) += s.k(i, j);
          out.damping(d[i], d[j]) += s.c(i, j);
        }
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
  // Each support's force acts at its node's displacement: in the modal
  // coordinates of plane a on plane b it is coefficient_ab phi_u phi_u^T. The
  // basis already holds the mean direct stiffness (kxx + kyy) / 2 (of a
  // table's first row). Constant supports are summed once; a table's share
  // is added at each speed.
  stiffness_ = damping_ = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  for (const auto* list : {&rotor.bearings, &rotor.seals})
    for (const auto& b : *list) {
      Support support{b, displacement_.row(basis.fe.mesh.NodeAt(b.location)).transpose(),
                      Coefficients(b).MeanStiffness()};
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
    }
}

std::vector<TwoPlaneMode> TwoPlaneRotor::WhirlModes(double spin, int count) const {
  const Eigen::Index m = omega_.size(), n = 2 * m;
  // First-order form in the balanced coordinates (W eta, eta'), W =
  // diag(omega, omega), as the one-plane solve (whirl_modes.cc):
  //   x' = [0 W; -(Lambda2 + dK) W^-1, -(D + Omega G)] x,  Lambda2 W^-1 = W.
  Eigen::VectorXd w(n);
  w << omega_, omega_;
  Eigen::MatrixXd stiffness = stiffness_, damping = damping_;
  for (const auto& s : tabulated_) Add(s, CoefficientsAt(s.record, spin * 60 / kTwoPi), stiffness, damping);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n) = w.asDiagonal();
  a.bottomLeftCorner(n, n) = -(stiffness * w.cwiseInverse().asDiagonal());
  a.bottomLeftCorner(n, n).diagonal() -= w;
  Eigen::MatrixXd d = -damping;
  d.diagonal().head(m) -= own_damping_;
  d.diagonal().tail(m) -= own_damping_;
  d.topRightCorner(m, m) -= spin * gyroscopic_;
  d.bottomLeftCorner(m, m) += spin * gyroscopic_;
  a.bottomRightCorner(n, n) = d;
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
    const Eigen::VectorXcd eta = v.head(n).cwiseQuotient(w.cast<std::complex<double>>());
    const Eigen::VectorXcd xs = displacement_.cast<std::complex<double>>() * eta.head(m);
    const Eigen::VectorXcd ys = displacement_.cast<std::complex<double>>() * eta.tail(m);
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
    by[static_cast<int>(whirl)].push_back({s.imag() / kTwoPi, -s.real() / std::abs(s), whirl});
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

}  // namespace studyrun::model
