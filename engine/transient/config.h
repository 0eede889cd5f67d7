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

/// A start on a steady backward orbit of the analytic model (computed per
/// run from the case's analytic solution; not a study setting): the contact
/// force F_r = -(N + j f) at t = 0, rotating at `precession_hz` (signed).
struct OrbitStart {
  double precession_hz = 0;
  double normal_force_n = 0;
  double friction_force_n = 0;
};

struct TransientConfig {
  std::vector<double> speeds_rpm;   ///< running speeds [rpm], > 0
  double duration_s = 10;           ///< simulated time [s], > 0
  double settle_fraction = 0.6;     ///< discarded leading fraction of the run, [0, 1)
  double initial_eccentricity = 1.0005;  ///< |Z_r(b)| / C_r at t = 0, > 0
  double initial_precession_hz = 0;      ///< initial precession of that displacement [Hz]
  /// initial.from: analytic. Start each run where the analytic model of the
  /// same case puts it: on the rolling-whirl orbit (precession -omega r / C_r)
  /// inside the first band's speeds, on the whip orbit (precession -whip_hz)
  /// above the whip onset, else at initial_precession_hz.
  bool initial_from_analytic = false;
  /// initial.impact_velocity: the contact point moves radially outward, into
  /// the stator, at this speed [m/s] at t = 0 (on top of the default start's
  /// eccentricity and precession): a start whose rub really begins, as a
  /// knock or a blade loss would begin it. Absent: at rest radially.
  std::optional<double> initial_impact_velocity;
  std::optional<OrbitStart> orbit_start;  ///< set per run when initial_from_analytic finds an orbit
  double relative_tolerance = 1e-6;      ///< integrator relative error per step
  double absolute_tolerance = 1e-10;     ///< integrator absolute error per step [m, m/s]
  int store_series = 0;                  ///< down-sampled time-history points per run (0 = none)
  /// The stored series as a sample rate [Hz] instead (series_rate_hz x
  /// duration_s points, at most 100,000): 20 points per period of a 75 Hz
  /// whip orbit is 1500 Hz, whatever the duration.
  std::optional<double> series_rate_hz;
  /// Points stored per run: store_series, or the sample rate's count.
  int SeriesPoints() const;
  /// Windows of the time-resolved precession track over the whole run
  /// (-1 = automatic: 100 when the speed varies, none at constant speed).
  int track_windows = -1;
  std::optional<SpeedProfile> speed_profile;  ///< linear ramp instead of constant speeds
};

}  // namespace studyrun::transient
