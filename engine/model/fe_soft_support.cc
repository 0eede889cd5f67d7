#include "engine/model/fe_soft_support.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <fmt/format.h>

namespace studyrun::model {

namespace {

// Below this ratio lambda_e1 / lambda_r2 the direct solve keeps ~1e-10.
constexpr double kSeparation = 1e6;

// The 2 x 2 problem K_rr a = lambda M_rr a of the bearings alone on the rigid
// motions (the shaft adds nothing there): Rayleigh-Ritz upper bounds of the two
// lowest modes of the whole rotor.
Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> RigidPair(const Eigen::Matrix2d& k, const Eigen::Matrix2d& m) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> solver(k, m);
  if (solver.info() != Eigen::Success || !(solver.eigenvalues()(0) > 0))
    throw std::invalid_argument(
        "model.rotor.bearings: the bearings do not hold the rotor's rigid-body motions: support it on bearings of "
        "stiffness > 0 at two or more locations");
  return solver;
}

// A mode's omega^2 must exceed its own round-off bound this many times (the
// bound is pessimistic by ~10: then omega^2 keeps ~1e-5; measured 7 % at 1x).
constexpr double kResolvable = 1e4;

// The round-off bound of the Rayleigh quotient x^T K x of a mass-normalised x:
// eps |x|^T |K| |x|. A rigid-like motion's x^T K x cancels the shaft's entries
// exactly; what is left below this bound is noise.
double RoundOff(const BandMatrix& k, const Eigen::VectorXd& x) {
  double sum = 0;
  for (int i = 0; i < k.size(); ++i)
    for (int j = std::max(0, i - BandMatrix::kHalfBandwidth); j <= std::min(k.size() - 1, i + BandMatrix::kHalfBandwidth); ++j)
      sum += std::abs(k(i, j)) * std::abs(x(i)) * std::abs(x(j));
  return std::numeric_limits<double>::epsilon() * sum;
}

std::string TooSoftReason(const BandMatrix& stiffness, const BandMatrix& bearings, double lambda, double noise) {
  double shaft = 0, softest = HUGE_VAL, stiffest = 0;
  for (int i = 0; i < stiffness.size(); ++i) {
    shaft = std::max(shaft, std::abs(stiffness(i, i)));
    if (bearings(i, i) > 0) softest = std::min(softest, bearings(i, i)), stiffest = std::max(stiffest, bearings(i, i));
  }
  return fmt::format(
      "model.rotor.bearings: a bearing of {:g} N/m beside others of up to {:g} N/m is too soft for double precision "
      "against the shaft's stiffness (entries up to {:g} N/m): the mode it holds (omega^2 = {:.3g} 1/s^2) lies below "
      "the round-off of the stiffness matrix ({:.3g}); stiffen it by a factor of at least {:.2g} or leave it out",
      softest, stiffest, shaft, lambda, noise, lambda > 0 ? std::max(1.0, kResolvable * noise / lambda) : 1e6);
}

}  // namespace

Eigen::MatrixXd RigidBodyMotions(const std::vector<double>& nodes) {
  const int n = static_cast<int>(nodes.size());
  const double middle = 0.5 * (nodes.front() + nodes.back());
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(2 * n, 2);
  for (int i = 0; i < n; ++i) {
    r(2 * i, 0) = 1;
    r(2 * i, 1) = nodes[static_cast<size_t>(i)] - middle;
    r(2 * i + 1, 1) = 1;
  }
  return r;
}

bool SupportsTooSoftForDirectSolve(const BandMatrix& stiffness, const BandMatrix& mass, const BandMatrix& bearings,
                                   const Eigen::MatrixXd& rigid) {
  const Eigen::Matrix2d krr = rigid.transpose() * bearings.TimesColumns(rigid);
  const Eigen::Matrix2d mrr = rigid.transpose() * mass.TimesColumns(rigid);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> solver(krr, mrr);
  if (solver.info() != Eigen::Success || !(solver.eigenvalues()(1) > 0)) return false;  // the direct solve reports it
  if (stiffness.size() <= 2) return false;
  // Both rigid motions below the round-off of the shaft's entries (a shaft far
  // stiffer than any material): the direct solve and the Sturm count below
  // cannot see the bearings at all.
  const Eigen::VectorXd r2 = rigid * solver.eigenvectors().col(1);
  if (solver.eigenvalues()(1) < kResolvable * RoundOff(stiffness, r2)) return true;
  // Only the rigid pair below sigma: the first bending mode lies above it.
  return CountEigenvaluesBelow(stiffness, mass, kSeparation * solver.eigenvalues()(1)) == 2;
}

LowestModes SolveSoftlySupportedModes(const BandMatrix& stiffness, const BandMatrix& mass, const BandMatrix& bearings,
                                      const Eigen::MatrixXd& rigid, int count) {
  const Eigen::Index n = stiffness.size();
  const Eigen::MatrixXd k = stiffness.Dense(), m = mass.Dense(), kb = bearings.Dense();
  // N: the last n - 2 columns of the Householder Q of M R span the vectors
  // M-orthogonal to both rigid motions.
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(m * rigid);
  const Eigen::MatrixXd basis = qr.householderQ() * Eigen::MatrixXd::Identity(n, n).rightCols(n - 2);
  const Eigen::MatrixXd kss = basis.transpose() * k * basis, mss = basis.transpose() * m * basis;
  // The coupling through the bearings alone: the shaft's K R vanishes exactly,
  // its round-off (~eps |K|) would dwarf the bearings.
  const Eigen::MatrixXd ksr = basis.transpose() * kb * rigid;
  const Eigen::Matrix2d krr = rigid.transpose() * kb * rigid, mrr = rigid.transpose() * m * rigid;

  // Bending modes: the inverted problem on the complement (the lowest to full
  // precision however fine the mesh), plus the rigid share a of each,
  // (K_rr - lambda M_rr) a = -K_rs y.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> bending(mss, kss);
  if (bending.info() != Eigen::Success)
    throw std::invalid_argument("model.rotor: the shaft's stiffness is not positive definite off its rigid-body motions");
  const Eigen::Index elastic = n - 2;
  // The split holds while the bearings' rigid pair lies far below the bending
  // modes (one stiff bearing beside a vanishing one does not: that rotor
  // pivots on the stiff one, and its soft mode is below the round-off).
  if (const auto pair = RigidPair(krr, mrr); !(pair.eigenvalues()(1) * kSeparation < 1 / bending.eigenvalues()(elastic - 1))) {
    const Eigen::VectorXd r1 = rigid * pair.eigenvectors().col(0);
    throw std::invalid_argument(TooSoftReason(stiffness, bearings, pair.eigenvalues()(0), RoundOff(stiffness, r1)));
  }
  std::vector<std::pair<double, Eigen::VectorXd>> modes;
  for (Eigen::Index i = 0; i < std::min<Eigen::Index>(elastic, std::max(0, count - 2) + 2); ++i) {
    const double mu = bending.eigenvalues()(elastic - 1 - i);
    if (!(mu > 0)) throw std::invalid_argument("model.rotor: the finite-element mass matrix is not positive definite");
    const double lambda = 1 / mu;
    const Eigen::VectorXd y = bending.eigenvectors().col(elastic - 1 - i);
    const Eigen::Vector2d a = -(krr - lambda * mrr).lu().solve(ksr.transpose() * y);
    modes.emplace_back(lambda, rigid * a + basis * y);
  }

  // The rigid pair: S(lambda) a = lambda M_rr a with the Schur complement
  // S = K_rr - K_rs (K_ss - lambda M_ss)^{-1} K_sr, iterated from the bearings'
  // own 2 x 2 problem (each step gains a factor lambda_r / lambda_e), and the
  // bending share y = -(K_ss - lambda M_ss)^{-1} K_sr a.
  const auto start = RigidPair(krr, mrr);
  for (int j = 0; j < 2; ++j) {
    double lambda = start.eigenvalues()(j);
    Eigen::Vector2d a = start.eigenvectors().col(j);
    Eigen::MatrixXd z;
    for (int iteration = 0; iteration < 3; ++iteration) {
      z = (kss - lambda * mss).llt().solve(ksr);
      const Eigen::Matrix2d schur = krr - ksr.transpose() * z;
      const auto step = RigidPair(0.5 * (schur + schur.transpose()), mrr);
      lambda = step.eigenvalues()(j);
      a = step.eigenvectors().col(j);
    }
    modes.emplace_back(lambda, rigid * a - basis * (z * a));
  }

  std::sort(modes.begin(), modes.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  if (static_cast<int>(modes.size()) < count) throw std::invalid_argument("model.rotor.modes: more modes than the mesh has");
  LowestModes out{Eigen::VectorXd(count), Eigen::MatrixXd(n, count)};
  for (int i = 0; i < count; ++i) {
    const Eigen::VectorXd& x = modes[static_cast<size_t>(i)].second;
    out.lambda(i) = modes[static_cast<size_t>(i)].first;
    out.shapes.col(i) = x / std::sqrt(x.dot(m * x));
  }
  return out;
}


LowestModes SolveSupportedRotorModes(const BandMatrix& stiffness, const BandMatrix& mass, const BandMatrix& bearings,
                                     const Eigen::MatrixXd& rigid, int count) {
  if (SupportsTooSoftForDirectSolve(stiffness, mass, bearings, rigid))
    return SolveSoftlySupportedModes(stiffness, mass, bearings, rigid, count);
  LowestModes out;
  try {
    out = SolveLowestModes(stiffness, mass, count);
  } catch (const std::invalid_argument&) {
    // A breakdown of K's factorisation with the supports in place (checked
    // before): the softest bearing is lost in the round-off.
    const Eigen::Matrix2d krr = rigid.transpose() * bearings.TimesColumns(rigid);
    const Eigen::Matrix2d mrr = rigid.transpose() * mass.TimesColumns(rigid);
    const auto pair = RigidPair(krr, mrr);
    const Eigen::VectorXd r1 = rigid * pair.eigenvectors().col(0);
    throw std::invalid_argument(TooSoftReason(stiffness, bearings, pair.eigenvalues()(0), RoundOff(stiffness, r1)));
  }
  // A lowest mode inside its round-off is noise, and so are the modes above it
  // (the inverted solve's error is relative to the lowest).
  if (count > 0) {
    const double noise = RoundOff(stiffness, out.shapes.col(0));
    if (!(out.lambda(0) > kResolvable * noise))
      throw std::invalid_argument(TooSoftReason(stiffness, bearings, out.lambda(0), noise));
  }
  return out;
}

}  // namespace studyrun::model
