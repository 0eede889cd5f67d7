#pragma once
// Settings of the transient rub simulation (analyses.transient of a study).
#include <optional>
#include <vector>

namespace studyrun::transient {

/// A linear run-up or run-down over the run.
struct SpeedProfile {
  double from_rpm = 0;
  double to_rpm = 0;
};

struct TransientConfig {
  std::vector<double> speeds_rpm;   ///< running speeds [rpm], > 0
  double duration_s = 10;           ///< simulated time [s], > 0
  double settle_fraction = 0.6;     ///< discarded leading fraction of the run, [0, 1)
  double initial_eccentricity = 1.0005;  ///< |Z_r(b)| / C_r at t = 0, > 0
  double initial_precession_hz = 0;      ///< initial precession of that displacement [Hz]
  double relative_tolerance = 1e-6;      ///< integrator relative error per step
  double absolute_tolerance = 1e-10;     ///< integrator absolute error per step [m, m/s]
  int store_series = 0;                  ///< down-sampled time-history points per run (0 = none)
  /// Windows of the time-resolved precession track over the whole run
  /// (-1 = automatic: 100 when the speed varies, none at constant speed).
  int track_windows = -1;
  std::optional<SpeedProfile> speed_profile;  ///< linear ramp instead of constant speeds
};

}  // namespace studyrun::transient
