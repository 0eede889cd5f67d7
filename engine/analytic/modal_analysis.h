#pragma once
// The modal analysis (analyses.modal, the `modes`, `mode_shapes` and
// `critical_speeds` views, the Campbell diagram): the whirl modes of the
// rotor's full model (every mode of a finite-element mesh, not the truncated
// set the rub analyses keep) at each requested running speed, with the
// gyroscopic moments at that speed; each mode's log decrement, its whirl
// direction read from its orbit at every station, optionally its shape; and
// the speeds where a forward mode crosses the 1x line.
#include <atomic>
#include <vector>

#include "engine/analytic/orbit.h"
#include "engine/model/model.h"
#include "engine/model/whirl_modes.h"

namespace studyrun::analytic {

struct ModalConfig {
  std::vector<double> speeds_rpm;  ///< running speeds >= 0 [rpm]
  int modes = 16;                  ///< frequencies kept per whirl direction at each speed
  bool shapes = false;             ///< store the mode shapes (`mode_shapes`)
  model::WhirlSolver solver = model::WhirlSolver::kAuto;  ///< not a study key: the tests' dense reference
};

struct WhirlModePoint {
  double speed_rpm = 0;
  bool forward = true;       ///< the eigenvalue's sense, Im s > 0 (what k counts within)
  Whirl whirl = Whirl::kForward;  ///< from the orbits (`mixed` where stations disagree)
  int k = 1;                 ///< 1 = the lowest of its direction at its speed
  double frequency_hz = 0;
  double damping_ratio = 0;
  double log_decrement = 0;  ///< delta = 2 pi zeta / sqrt(1 - zeta^2) = -2 pi Re s / |Im s|
};

/// One station of one mode, normalised: the largest amplitude of the mode
/// over its stations and directions is 1, and there its phase is 0.
struct ModeShapePoint {
  double speed_rpm = 0;
  Whirl whirl = Whirl::kForward;
  int k = 1;
  int node = 0;  ///< station index from z = 0 (a mesh node)
  double z = 0;  ///< [m]
  double x_amplitude = 0, x_phase_deg = 0, y_amplitude = 0, y_phase_deg = 0;
};

/// Where a mode's damped frequency equals the running speed: a forward mode's
/// (and, on the two-plane model, a backward or mixed one's).
struct CriticalSpeed {
  int k = 1;                 ///< the mode's rank within its whirl word
  Whirl whirl = Whirl::kForward;
  double speed_rpm = 0;
  double damping_ratio = 0;  ///< of that mode at that speed
};

struct ModalResult {
  std::vector<WhirlModePoint> modes;        ///< speeds in the order given
  std::vector<ModeShapePoint> shapes;       ///< empty unless config.shapes
  std::vector<CriticalSpeed> critical_speeds;  ///< ascending in k, then speed
  /// A stop request (Ctrl-C) came between two speeds: the result is partial
  /// and its case is discarded, to run again on resume.
  bool interrupted = false;
};

/// The log decrement of a damping ratio in [0, 1).
double LogDecrement(double damping_ratio);

/// The modal analysis of one case; `stop` (Ctrl-C) is read before each speed.
/// A finite-element rotor on anisotropic or cross-coupled bearings or seals,
/// or on pedestals, is solved on the two-plane model (two_plane.h: its modes,
/// their whirl and shapes, and the crossings of 1x by forward, backward and
/// mixed modes), every other rotor on its one-plane model (forward crossings).
ModalResult EvaluateModal(const ModalConfig& config, const model::Model& model,
                          const std::atomic<bool>* stop = nullptr);

}  // namespace studyrun::analytic
