#pragma once
// The unbalance response (analyses.unbalance, the `unbalance_response` and
// `bearing_loads` views): the steady synchronous response of the rotor's
// full modal model to unbalances rotating with the shaft. One plane:
//   (Lambda - Omega^2 I + j Omega (D - j Omega G)) H = sum_u S(z_u)^T U_u Omega^2 e^{j phi_u},
//   Z(z) = S(z) H,   x + j y = Z e^{j Omega t}
// (S: the displacement per unit modal coordinate, rotor_stations.h). At a
// probe along angle theta the reading is Re(P e^{j Omega t}), P = Z e^{-j theta}:
// amplitudes 0-peak; phases in degrees, negative = lagging the unbalance's
// angular reference on the shaft. Bearing loads: (k + j Omega c) Z at each bearing.
// A finite-element rotor on anisotropic, cross-coupled or tabulated supports,
// or on pedestals, is solved on the two-plane model (two_plane.h): x and y
// each on the same modal basis, orbits elliptical.
#include <optional>
#include <vector>

#include "engine/model/model.h"

namespace studyrun::analytic {

struct UnbalanceMass {
  std::optional<double> location;  ///< [m] along the rotor (none on a Jeffcott rotor)
  double magnitude = 0;            ///< m e [kg m]
  double phase_deg = 0;            ///< its angle on the shaft from the x axis at t = 0
};

struct UnbalanceProbe {
  std::optional<double> location;  ///< [m] (none on a Jeffcott rotor)
  double angle_deg = 0;            ///< its direction, from x towards y
};

struct UnbalanceConfig {
  std::vector<double> speeds_rpm;
  std::vector<UnbalanceMass> unbalances;
  std::vector<UnbalanceProbe> probes;
  /// Not a study key: a finite-element rotor on isotropic supports through
  /// the two-plane model too (the tests' check that both models agree).
  bool two_plane = false;
};

struct UnbalancePoint {
  double speed_rpm = 0;
  int probe = 1;            ///< 1 = the first of analyses.unbalance.probes
  double amplitude_m = 0;   ///< 0-peak, along the probe
  double phase_deg = 0;     ///< of the probe's reading
  double major_m = 0, minor_m = 0;  ///< the orbit's semi-axes at the probe's location
};

struct BearingLoadPoint {
  double speed_rpm = 0;
  int bearing = 1;  ///< 1 = the first of model.rotor.bearings (a Jeffcott rotor: its spring)
  double z = 0;     ///< [m]
  double major_n = 0, minor_n = 0;  ///< semi-axes of the rotating load, 0-peak
  double x_amplitude_n = 0, x_phase_deg = 0, y_amplitude_n = 0, y_phase_deg = 0;
};

struct UnbalanceResult {
  std::vector<UnbalancePoint> response;         ///< speed by speed, probe by probe
  std::vector<BearingLoadPoint> bearing_loads;  ///< speed by speed, bearing by bearing
};

/// Throws std::invalid_argument for an unbalance or probe off the rotor.
UnbalanceResult EvaluateUnbalance(const UnbalanceConfig& config, const model::Model& model);

}  // namespace studyrun::analytic
