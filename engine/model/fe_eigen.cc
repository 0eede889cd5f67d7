#include "engine/model/fe_eigen.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace studyrun::model {

namespace {

constexpr int kHalfBandwidth = BandMatrix::kHalfBandwidth;
// Below this many degrees of freedom the dense solver is as fast.
constexpr int kDenseBelow = 80;

const char* kNotPositiveDefinite =
    "model.rotor.bearings: the rotor's stiffness matrix is not positive definite (the rotor can move as a rigid "
    "body): support it on bearings at two or more locations";

// Banded Cholesky A = L L^T of a symmetric positive definite matrix of
// half-bandwidth p: L(i, j) stored as l[i][i - j], 0 <= i - j <= p.
class BandedCholesky {
 public:
  explicit BandedCholesky(const BandMatrix& a) : n_(a.size()), l_(n_, kHalfBandwidth + 1) {
    l_.setZero();
    for (int i = 0; i < n_; ++i) {
      for (int j = std::max(0, i - kHalfBandwidth); j <= i; ++j) {
        double s = a(i, j);
        for (int k = std::max(0, i - kHalfBandwidth); k < j; ++k) s -= L(i, k) * L(j, k);
        if (i == j) {
          if (!(s > 0)) throw std::invalid_argument(kNotPositiveDefinite);
          l_(i, 0) = std::sqrt(s);
        } else {
          l_(i, i - j) = s / L(j, j);
        }
      }
    }
  }
  /// x = A^{-1} b.
  void Solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    x = b;
    for (int i = 0; i < n_; ++i) {
      for (int k = std::max(0, i - kHalfBandwidth); k < i; ++k) x(i) -= L(i, k) * x(k);
      x(i) /= l_(i, 0);
    }
    for (int i = n_ - 1; i >= 0; --i) {
      for (int k = i + 1; k <= std::min(n_ - 1, i + kHalfBandwidth); ++k) x(i) -= L(k, i) * x(k);
      x(i) /= l_(i, 0);
    }
  }

 private:
  double L(int i, int j) const { return l_(i, i - j); }
  int n_;
  Eigen::MatrixXd l_;
};

}  // namespace

// The negative pivots of the LDL^T factorisation of K - sigma M (Sylvester's
// law of inertia).
int CountEigenvaluesBelow(const BandMatrix& k, const BandMatrix& m, double sigma) {
  const int n = k.size();
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, kHalfBandwidth + 1);  // l(i, i - j) = L(i, j); l(i, 0) = d_i
  int negative = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - kHalfBandwidth); j <= i; ++j) {
      double s = k(i, j) - sigma * m(i, j);
      for (int q = std::max(0, i - kHalfBandwidth); q < j; ++q) s -= l(i, i - q) * l(j, j - q) * l(q, 0);
      if (i == j) {
        if (s == 0) s = 1e-300;  // sigma on an eigenvalue: count it as above
        l(i, 0) = s;
        if (s < 0) ++negative;
      } else {
        l(i, i - j) = s / l(j, 0);
      }
    }
  }
  return negative;
}

namespace {

// The dense solution of the inverted problem M x = mu K x, mu = 1/lambda: the
// lowest modes are the largest mu, which the solver gets to full relative
// precision even when stiff bearings make lambda_max / lambda_1 huge (the
// direct form K x = lambda M x loses ~1e-6 of omega_1 to 1e12 N/m bearings).
LowestModes DenseInverted(const Eigen::MatrixXd& stiffness, const Eigen::MatrixXd& mass, int count) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(mass, stiffness);
  if (solver.info() != Eigen::Success) throw std::invalid_argument(kNotPositiveDefinite);
  const auto n = solver.eigenvalues().size();
  LowestModes out{Eigen::VectorXd(count), Eigen::MatrixXd(stiffness.rows(), count)};
  for (int i = 0; i < count; ++i) {
    const double mu = solver.eigenvalues()(n - 1 - i);  // ascending: the lowest frequency is last
    if (!(mu > 0)) throw std::invalid_argument("model.rotor: the finite-element mass matrix is not positive definite");
    out.lambda(i) = 1 / mu;
    out.shapes.col(i) = solver.eigenvectors().col(n - 1 - i) / std::sqrt(mu);  // x^T K x = 1 -> x^T M x = 1
  }
  return out;
}

// Lanczos on the operator A = K^{-1} M, self-adjoint in the M inner product,
// m steps, then Rayleigh-Ritz of A on the Krylov basis Q (Q^T M Q = I):
// H = Q^T M A Q, whose largest eigenvalues theta are 1/lambda of the lowest
// modes. (Projecting K itself instead would multiply the round-off in Q by
// the bearing stiffness.) Empty result when a check fails.
LowestModes Lanczos(const BandMatrix& k, const BandMatrix& m, const BandedCholesky& factor, int count, int steps) {
  const int n = k.size();
  Eigen::MatrixXd q(n, steps), mq(n, steps), aq(n, steps);  // the basis, M Q and A Q
  Eigen::VectorXd v(n), w(n);
  // A start vector without symmetry (a fixed, deterministic sequence), so that
  // no family of modes is orthogonal to it.
  for (int i = 0; i < n; ++i) v(i) = 1.0 + 0.5 * std::sin(1.618 * i + 0.3) + 0.25 * std::cos(2.718 * i * i);
  int built = 0;
  for (int j = 0; j < steps; ++j) {
    if (j > 0) {
      factor.Solve(mq.col(j - 1), v);
      aq.col(j - 1) = v;
    }
    for (int pass = 0; pass < 2; ++pass)  // full reorthogonalisation, twice
      for (int i = 0; i < j; ++i) v -= q.col(i) * mq.col(i).dot(v);
    w = m.Times(v);
    const double norm = std::sqrt(v.dot(w));
    if (!(norm > 1e-300)) break;  // the Krylov space is exhausted
    q.col(j) = v / norm;
    mq.col(j) = w / norm;
    built = j + 1;
  }
  if (built < count) return {};
  factor.Solve(mq.col(built - 1), v);
  aq.col(built - 1) = v;
  const Eigen::MatrixXd h = mq.leftCols(built).transpose() * aq.leftCols(built);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> small(0.5 * (h + h.transpose()));
  if (small.info() != Eigen::Success) return {};
  LowestModes out{Eigen::VectorXd(count), Eigen::MatrixXd(n, count), /*iterative=*/true};
  for (int i = 0; i < count; ++i) {
    const double theta = small.eigenvalues()(built - 1 - i);
    if (!(theta > 0)) return {};
    out.lambda(i) = 1 / theta;
    out.shapes.col(i) = q.leftCols(built) * small.eigenvectors().col(built - 1 - i);
    out.shapes.col(i) /= std::sqrt(out.shapes.col(i).dot(m.Times(out.shapes.col(i))));
  }
  // Residual of each kept pair in the iterated operator, well scaled however
  // stiff the bearings: || A x - x / lambda ||_M relative to || x / lambda ||_M = 1 / lambda.
  for (int i = 0; i < count; ++i) {
    const Eigen::VectorXd x = out.shapes.col(i);
    factor.Solve(m.Times(x), v);
    v -= x / out.lambda(i);
    if (std::sqrt(v.dot(m.Times(v))) * out.lambda(i) > 1e-10) return {};
  }
  // No mode missed below the highest kept one.
  if (CountEigenvaluesBelow(k, m, out.lambda(count - 1) * (1 + 1e-9)) != count) return {};
  return out;
}

}  // namespace

LowestModes SolveLowestModesDense(const BandMatrix& stiffness, const BandMatrix& mass, int count) {
  return DenseInverted(stiffness.Dense(), mass.Dense(), count);
}

LowestModes SolveLowestModes(const BandMatrix& stiffness, const BandMatrix& mass, int count) {
  const int n = stiffness.size();
  if (n < kDenseBelow || 3 * count + 20 >= n) return SolveLowestModesDense(stiffness, mass, count);
  const BandedCholesky factor(stiffness);
  for (int steps = count + 12; steps < n; steps *= 2) {
    LowestModes out = Lanczos(stiffness, mass, factor, count, steps);
    if (out.lambda.size() == count) return out;
  }
  return SolveLowestModesDense(stiffness, mass, count);
}

}  // namespace studyrun::model
