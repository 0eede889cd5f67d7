#include "engine/model/whirl_modes.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "engine/common/units.h"
#include "engine/model/whirl_arnoldi.h"

namespace studyrun::model {

namespace {

using Complex = std::complex<double>;

// Below this many modes the dense solve is as fast as the iteration.
constexpr Eigen::Index kDenseBelow = 24;

// The count lowest of each direction, ascending; overdamped (real)
// eigenvalues left out, and with `cut` also those damped beyond kOverdamped.
WhirlSolution Select(std::vector<WhirlEigenpair> pairs, int count, bool cut) {
  WhirlSolution out;
  for (auto& p : pairs) {
    if (std::abs(p.s.imag()) <= 1e-9 * std::abs(p.s)) continue;  // overdamped: no whirl
    if (cut && !(p.DampingRatio() < kOverdamped)) continue;
    (p.s.imag() > 0 ? out.forward : out.backward).push_back(std::move(p));
  }
  auto by_frequency = [](const WhirlEigenpair& x, const WhirlEigenpair& y) { return std::abs(x.s.imag()) < std::abs(y.s.imag()); };
  const auto keep = static_cast<size_t>(std::max(count, 0));
  for (auto* side : {&out.forward, &out.backward}) {
    std::stable_sort(side->begin(), side->end(), by_frequency);
    if (side->size() > keep) side->resize(keep);
  }
  return out;
}

// Every eigenpair of the balanced first-order matrix (whirl_arnoldi.h).
std::vector<WhirlEigenpair> DensePairs(const FirstOrderWhirl& problem, bool vectors) {
  const Eigen::MatrixXcd a = problem.Dense();
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(a, vectors);
  std::vector<WhirlEigenpair> out;
  for (Eigen::Index k = 0; k < a.rows(); ++k) {
    WhirlEigenpair p{solver.eigenvalues()(k), {}};
    if (vectors) p.eta = problem.ModalCoordinates(solver.eigenvectors().col(k));
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

double WhirlEigenpair::FrequencyHz() const { return std::abs(s.imag()) / kTwoPi; }
double WhirlEigenpair::DampingRatio() const { return -s.real() / std::abs(s); }

WhirlSolution SolveWhirlModes(const ModalRotor& rotor, double spin, int count, bool vectors, WhirlSolver solver) {
  const FirstOrderWhirl problem(rotor, spin);
  if (solver == WhirlSolver::kAuto && problem.Modes() >= kDenseBelow) {
    if (auto pairs = ArnoldiLowestWhirl(problem, count, vectors)) {
      WhirlSolution out = Select(std::move(*pairs), count, true);
      out.iterative = true;
      return out;
    }
  }
  return Select(DensePairs(problem, vectors), count, true);
}

std::vector<WhirlMode> WhirlModes(const ModalRotor& rotor, double spin, int count) {
  // Every eigenvalue, and every complex one kept: what the analytic
  // receptance's damped resonances have always read.
  const WhirlSolution solved = Select(DensePairs(FirstOrderWhirl(rotor, spin), false), count, false);
  std::vector<WhirlMode> out;
  for (const auto* side : {&solved.forward, &solved.backward})
    for (const auto& p : *side) out.push_back({p.FrequencyHz(), p.DampingRatio(), p.s.imag() > 0});
  return out;
}

}  // namespace studyrun::model
