#pragma once
// Static deflection and bearing loads under gravity (analyses.static,
// `static_deflection` and `static_bearing_loads` views). Gravity acts along
// -y with g = 9.80665 m/s^2. A finite-element rotor: K q = -g M r, r the
// unit translation (1 on every displacement, 0 on every slope), the
// work-equivalent load of its distributed and lumped mass; a uniform
// pinned-pinned beam: the closed form y(z) = -q z (L^3 - 2 L z^2 + z^3) / (24 E I),
// q = rho A g, reactions q L / 2; a Jeffcott rotor: y = -m g / k.
#include <vector>

#include "engine/model/model.h"

namespace studyrun::analytic {

inline constexpr double kStandardGravity = 9.80665;  ///< [m/s^2]

struct StaticConfig {
  bool gravity = false;  ///< true: the deflection and bearing loads under the rotor's weight
};

struct StaticDeflectionPoint {
  int node = 0;             ///< station from z = 0, as in `mode_shapes`
  double z = 0;             ///< [m]
  double deflection_m = 0;  ///< y, negative downward
};

struct StaticBearingLoad {
  int bearing = 1;     ///< 1 = the first of model.rotor.bearings (a beam: its pins at 0 and L; a Jeffcott: its spring)
  double z = 0;        ///< [m]
  double load_n = 0;   ///< the downward load the rotor puts on it
};

struct StaticResult {
  std::vector<StaticDeflectionPoint> deflection;
  std::vector<StaticBearingLoad> bearing_loads;
};

/// Nothing when config.gravity is false.
StaticResult EvaluateStatic(const StaticConfig& config, const model::Model& model);

}  // namespace studyrun::analytic
