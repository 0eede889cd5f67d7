#pragma once
// Everything computed for one case: what the store writes.
#include <optional>
#include <string>
#include <vector>

#include "engine/analytic/whirl_bands.h"

namespace studyrun::study {

struct FrictionCurvePoint {
  double frequency_hz;
  double mu_required;  ///< NaN where Re S = 0
  double re_s, im_s;   ///< [m/N]
};

struct SynchronousPoint {
  double speed_rpm;
  int branch;  ///< 1 = the (larger-N) solution, 2 = a second one where two exist; 0 = none
  double normal_force_n;
  double phase_rad;
};

struct AnalyticCaseResult {
  double max_frequency_hz = 0;
  analytic::WhirlAnalysis whirl;
  /// Running speeds [rpm] of each band's edges (rolling without slip), and the whip onset.
  std::vector<std::pair<double, double>> band_rpm;
  std::optional<double> onset_rpm;
  std::vector<FrictionCurvePoint> curve;
  std::vector<SynchronousPoint> synchronous;
};

struct SeriesPoint {
  double t_s, rotor_x, rotor_y, stator_x, stator_y, normal_force, slip_velocity, speed_rpm;
};

/// One window of the time-resolved precession of a run whose speed varies.
struct TrackPoint {
  double t_s;              ///< window centre [s]
  double speed_rpm;        ///< mean running speed in the window
  double precession_hz;    ///< signed mean precession rate of e in the window
  double contact_fraction;
  double mean_normal_force_n;
};

struct TransientRunResult {
  double speed_rpm = 0;
  bool failed = false;
  std::string error;
  std::string regime;  ///< contract names: no_contact, partial_rub, ..., failed
  double precession_hz = 0, slip_ratio = 0, contact_fraction = 0, mean_eccentricity = 0;
  double peak_normal_force_n = 0, mean_normal_force_n = 0;
  double spectrum_forward_hz = 0, spectrum_backward_hz = 0, dominant_hz = 0;
  double end_speed_rpm = 0;
  long steps = 0, rejected_steps = 0;
  double wall_s = 0;
  std::vector<SeriesPoint> series;
  std::vector<TrackPoint> track;
};

struct CaseResult {
  int64_t case_id = 0;
  bool seen_before = false;  ///< stored earlier (pending or failed): replace its partial results
  bool failed = false;
  std::string error;
  double elapsed_s = 0;
  std::optional<AnalyticCaseResult> analytic;
  std::vector<TransientRunResult> transient;
};

/// A case counts as failed when it, or any of its transient runs, failed.
inline bool AnyFailure(const CaseResult& r) {
  if (r.failed) return true;
  for (const auto& t : r.transient)
    if (t.failed) return true;
  return false;
}

}  // namespace studyrun::study
