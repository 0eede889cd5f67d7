#pragma once
// The whirl modes of a rotor spinning at a constant speed: the complex
// eigenvalues of its modal equations (modal_rotor.h) with the gyroscopic
// matrix at that speed. What the modal analysis (analyses.modal, the `modes`
// view) and the Campbell diagram show.
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "engine/model/modal_rotor.h"

namespace studyrun::model {

struct WhirlMode {
  double frequency_hz = 0;   ///< |Im s| / 2 pi of the eigenvalue s
  double damping_ratio = 0;  ///< -Re s / |s|
  bool forward = true;       ///< Im s > 0: whirling with the spin
};

/// The whirl modes at spin `spin_rad_s`, the `count` lowest of each
/// direction, forward first, each ascending in frequency. Eigenvalues s of
///   s^2 eta + s (D - j spin G) eta + Lambda eta = 0,
/// with eta ~ e^{s t}; overdamped (real) eigenvalues have no whirl and are
/// left out. Dense; every complex eigenvalue counts (the analytic receptance's resonances).
std::vector<WhirlMode> WhirlModes(const ModalRotor& rotor, double spin_rad_s, int count);

/// One eigenpair: s and its modal coordinates eta (unit 2-norm; empty when
/// vectors were not asked for).
struct WhirlEigenpair {
  std::complex<double> s;
  Eigen::VectorXcd eta;
  double FrequencyHz() const;
  double DampingRatio() const;
};

enum class WhirlSolver {
  kAuto,   ///< shift-invert Arnoldi where it pays, checked; else (or when a check fails) dense
  kDense,  ///< every eigenvalue of the first-order matrix (the reference)
};

struct WhirlSolution {
  std::vector<WhirlEigenpair> forward, backward;  ///< the `count` lowest of each, ascending in frequency
  bool iterative = false;                         ///< found by the checked Arnoldi iteration
};

/// Damping ratios from here up are overdamped for the modal analysis: no
/// whirl, left out like real eigenvalues (the amplitude falls by e^56 or more
/// per period). sqrt(8)/3, where |s| = 3 |Im s|: the iteration's reach.
inline constexpr double kOverdamped = 0.94280904158206336;

/// The same modes with their vectors, by the solver chosen, without the
/// overdamped ones (damping ratio >= kOverdamped).
WhirlSolution SolveWhirlModes(const ModalRotor& rotor, double spin_rad_s, int count, bool vectors,
                              WhirlSolver solver = WhirlSolver::kAuto);

}  // namespace studyrun::model
