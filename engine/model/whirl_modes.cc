#include "engine/model/whirl_modes.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "engine/common/units.h"

namespace studyrun::model {

std::vector<WhirlMode> WhirlModes(const ModalRotor& rotor, double spin, int count) {
  const auto n = static_cast<Eigen::Index>(rotor.modes.size());
  // First-order form in the balanced coordinates x = (W eta, eta'), W =
  // diag(omega_n): x' = A x, A = [0 W; -W -(D - j spin G)]. Its norm is
  // omega_max, not omega_max^2, so the lowest frequencies keep their relative
  // precision when the full model's highest mode is far above them.
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double w = rotor.modes[static_cast<size_t>(i)].natural_frequency;
    a(i, n + i) = w;
    a(n + i, i) = -w;
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto ui = static_cast<size_t>(i), uj = static_cast<size_t>(j);
      a(n + i, n + j) = -std::complex<double>(rotor.Damping(ui, uj), -spin * rotor.Gyroscopic(ui, uj));
    }
  }
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(a, /*computeEigenvectors=*/false);
  std::vector<WhirlMode> forward, backward;
  for (Eigen::Index k = 0; k < 2 * n; ++k) {
    const std::complex<double> s = solver.eigenvalues()(k);
    if (std::abs(s.imag()) <= 1e-9 * std::abs(s)) continue;  // overdamped: no whirl
    WhirlMode m{std::abs(s.imag()) / kTwoPi, -s.real() / std::abs(s), s.imag() > 0};
    (m.forward ? forward : backward).push_back(m);
  }
  auto by_frequency = [](const WhirlMode& x, const WhirlMode& y) { return x.frequency_hz < y.frequency_hz; };
  std::sort(forward.begin(), forward.end(), by_frequency);
  std::sort(backward.begin(), backward.end(), by_frequency);
  const auto keep = static_cast<size_t>(std::max(count, 0));
  if (forward.size() > keep) forward.resize(keep);
  if (backward.size() > keep) backward.resize(keep);
  forward.insert(forward.end(), backward.begin(), backward.end());
  return forward;
}

}  // namespace studyrun::model
