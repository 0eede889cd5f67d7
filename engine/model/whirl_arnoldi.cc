#include "engine/model/whirl_arnoldi.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>

#include <Eigen/Eigenvalues>

namespace studyrun::model {

namespace {

using Complex = std::complex<double>;

constexpr double kResidual = 1e-11;   // accepted Ritz residual, relative to |theta|
constexpr double kReach = 3.0;        // R >= kReach x the highest kept frequency: 1 / sqrt(1 - kOverdamped^2)

}  // namespace

FirstOrderWhirl::FirstOrderWhirl(const ModalRotor& rotor, double spin) {
  const auto n = static_cast<Eigen::Index>(rotor.modes.size());
  w_.resize(n);
  e_.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto ui = static_cast<size_t>(i);
    w_(i) = rotor.modes[ui].natural_frequency;
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto uj = static_cast<size_t>(j);
      e_(i, j) = Complex(rotor.Damping(ui, uj), -spin * rotor.Gyroscopic(ui, uj));
    }
  }
}

Eigen::MatrixXcd FirstOrderWhirl::Dense() const {
  const Eigen::Index n = Modes();
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a(i, n + i) = w_(i);
    a(n + i, i) = -w_(i);
  }
  a.bottomRightCorner(n, n) = -e_;
  return a;
}

void FirstOrderWhirl::ApplyInverse(const Eigen::VectorXcd& x, Eigen::VectorXcd& y) const {
  const Eigen::Index n = Modes();
  y.resize(2 * n);
  y.tail(n) = x.head(n).cwiseQuotient(w_.cast<Complex>());
  y.head(n) = -(x.tail(n) + e_ * y.tail(n)).cwiseQuotient(w_.cast<Complex>());
}

Eigen::VectorXcd FirstOrderWhirl::ModalCoordinates(const Eigen::VectorXcd& x) const {
  Eigen::VectorXcd eta = x.head(Modes()).cwiseQuotient(w_.cast<Complex>());
  return eta / eta.norm();
}

std::optional<std::vector<WhirlEigenpair>> ArnoldiLowestWhirl(const FirstOrderWhirl& problem, int count, bool vectors) {
  const Eigen::Index n = 2 * problem.Modes();
  const Eigen::Index limit = n / 2;
  Eigen::Index m = std::min<Eigen::Index>(limit, 4 * count + 24);
  if (count < 1 || m < 2 * count) return std::nullopt;
  Eigen::MatrixXcd v(n, limit + 1);
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(limit + 1, limit);
  // A fixed start vector without symmetry, so that no family of modes is
  // orthogonal to it (and the result is the same on every run).
  for (Eigen::Index i = 0; i < n; ++i)
    v(i, 0) = Complex(1.0 + 0.5 * std::sin(1.618 * static_cast<double>(i) + 0.3),
                      0.25 * std::cos(2.718 * static_cast<double>(i * i)));
  v.col(0).normalize();
  Eigen::VectorXcd w(n);
  Eigen::Index built = 0;  // columns of v with their h column done
  while (true) {
    for (Eigen::Index j = built; j < m; ++j) {
      problem.ApplyInverse(v.col(j), w);
      for (int pass = 0; pass < 2; ++pass) {  // classical Gram-Schmidt, twice
        const Eigen::VectorXcd c = v.leftCols(j + 1).adjoint() * w;
        w.noalias() -= v.leftCols(j + 1) * c;
        h.col(j).head(j + 1) += c;
      }
      const double norm = w.norm();
      if (!(norm > 1e-14 * h.col(j).head(j + 1).norm())) return std::nullopt;  // an invariant subspace: let the dense solve answer
      h(j + 1, j) = norm;
      v.col(j + 1) = w / norm;
    }
    built = m;
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> ritz(h.topLeftCorner(m, m), /*computeEigenvectors=*/true);
    if (ritz.info() != Eigen::Success) return std::nullopt;
    const double beta = std::abs(h(m, m - 1));
    std::vector<Eigen::Index> order(static_cast<size_t>(m));
    std::iota(order.begin(), order.end(), Eigen::Index{0});
    std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
      return std::abs(ritz.eigenvalues()(a)) > std::abs(ritz.eigenvalues()(b));
    });
    // The converged prefix, largest |theta| (smallest |s|) first.
    std::vector<Eigen::Index> found;
    for (Eigen::Index k : order) {
      const Complex theta = ritz.eigenvalues()(k);
      const double residual = beta * std::abs(ritz.eigenvectors()(m - 1, k)) / ritz.eigenvectors().col(k).norm();
      if (!(std::abs(theta) > 0) || residual > kResidual * std::abs(theta)) break;
      found.push_back(k);
    }
    if (!found.empty()) {
      const double reach = 1 / std::abs(ritz.eigenvalues()(found.back()));  // R: every |s| <= R found
      std::vector<double> forward, backward;
      for (Eigen::Index k : found) {
        const Complex s = 1.0 / ritz.eigenvalues()(k);
        if (std::abs(s.imag()) <= 1e-9 * std::abs(s) || !(-s.real() / std::abs(s) < kOverdamped)) continue;
        (s.imag() > 0 ? forward : backward).push_back(std::abs(s.imag()));
      }
      auto covered = [&](std::vector<double>& side) {
        if (side.size() < static_cast<size_t>(count)) return false;
        std::nth_element(side.begin(), side.begin() + (count - 1), side.end());
        return kReach * side[static_cast<size_t>(count - 1)] <= reach;
      };
      if (covered(forward) && covered(backward)) {
        std::vector<WhirlEigenpair> out;
        for (Eigen::Index k : found) {
          WhirlEigenpair p{1.0 / ritz.eigenvalues()(k), {}};
          if (vectors) p.eta = problem.ModalCoordinates(v.leftCols(m) * ritz.eigenvectors().col(k));
          out.push_back(std::move(p));
        }
        return out;
      }
    }
    if (m == limit) return std::nullopt;
    m = std::min(limit, m + m / 2);
  }
}

}  // namespace studyrun::model
