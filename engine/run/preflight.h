#pragma once
// Pre-flight: what needs the physics of a study's cases before any of them
// runs. The plan enumerates, validates and hashes; it builds no model. Each
// analysis contributes here what it must know first: the transient its
// limits (modes and stator coordinates its state holds, a settled window per
// run) and how long its runs will be, the analytic analysis whether its sweep
// covers the fastest rolling, the model its plausibility warnings. `plan`,
// `run` and `submit` call it before they write anything.
#include <string>
#include <vector>

#include "engine/study/plan.h"

namespace studyrun::run {

/// The first case's rotor at rest, for `plan` to print, so that a user sees
/// at once whether the analytic sweep covers its modes.
struct FirstCase {
  std::vector<double> natural_frequencies_hz;  ///< the modes the analyses keep
  /// The rotor's supports are anisotropic, cross-coupled, tabulated or on
  /// pedestals: natural_frequencies_hz are then the two-plane model's at rest
  /// (the lowest as many as the one-plane model keeps), what the modal
  /// analysis and the unbalance response read.
  bool two_plane = false;
  double sweep_hz = 0;                         ///< the analytic sweep's end (0: no analytic analysis)
  bool sweep_derived = false;                  ///< derived from the model (max_frequency_hz not given)
};

struct PreflightReport {
  /// Valid but worth knowing (a slip of units, runs far longer than usual),
  /// one line each, in the order the cases show them.
  std::vector<std::string> warnings;
};

/// Throws study::InputError (file:line:col of the keys, each distinct issue
/// once, at most 20) for what would make a case's runs fail or mean nothing;
/// otherwise returns the warnings.
PreflightReport Preflight(const study::Plan& plan);

/// The first case's natural frequencies and analytic sweep (a plan of no case: none).
FirstCase DescribeFirstCase(const study::Plan& plan);

}  // namespace studyrun::run
