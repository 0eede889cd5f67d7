#pragma once
// What one transient run observes: the regime of the contract and the
// statistics of its settled window, with the optional time history and
// precession track.
#include <string>
#include <vector>

namespace studyrun::transient {

/// The contract's regimes; Name() gives the one spelling used everywhere
/// (the SQL `transient.regime` column, the `regimes` table, the plots).
enum class Regime { kNoContact, kPartialRub, kForwardRub, kBackwardWhirl, kBackwardWhip, kFailed };

struct RegimeInfo {
  Regime regime;
  const char* name;
  const char* meaning;
};
/// Every regime, in the order above.
const std::vector<RegimeInfo>& Regimes();
const char* Name(Regime r);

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

/// What one contact of a run observes over the settled window (the
/// `transient_contacts` view; contact 1 = model.contacts[0], the shorthand's).
/// The regime is the run's regime rule (ClassifyRegime) applied to this
/// contact's own contact fraction, precession and slip.
struct ContactRunResult {
  Regime regime = Regime::kFailed;
  double precession_hz = 0, slip_ratio = 0;  ///< NaN (stored NULL) without contact in the window
  double contact_fraction = 0;
  double mean_eccentricity = 0;  ///< mean |e_k| / C_r,k
  double peak_normal_force_n = 0, mean_normal_force_n = 0;
  double spectrum_forward_hz = 0, spectrum_backward_hz = 0, dominant_hz = 0;  ///< of e_k
};

struct TransientRunResult {
  double speed_rpm = 0;
  bool failed = false;
  bool interrupted = false;  ///< stopped by a signal before its end (failed too): not a result
  std::string error;
  Regime regime = Regime::kFailed;
  double precession_hz = 0, slip_ratio = 0;  ///< NaN (stored NULL) for a run without contact in its window
  double contact_fraction = 0, mean_eccentricity = 0;
  double peak_normal_force_n = 0, mean_normal_force_n = 0;
  double spectrum_forward_hz = 0, spectrum_backward_hz = 0, dominant_hz = 0;
  double end_speed_rpm = 0;
  /// Every contact's own statistics, contact 1 first (a completed run; one
  /// entry for one contact, equal to the run's). With several contacts the
  /// run's regime is the most severe of theirs (SevereFirst, simulate.h) and
  /// the run's statistics above are those of `deciding_contact`, the first
  /// contact with that regime; the series and the track follow contact 1.
  std::vector<ContactRunResult> contacts;
  size_t deciding_contact = 0;  ///< 0-based
  /// The run in the analytic model's words (filled by run/, empty = NULL):
  /// `regime`, but a bouncing whip, backward precession at the coupled
  /// frequency with intermittent contact, is backward_whip (run/regime_words.h).
  std::string observed_regime;
  /// The regime the analytic model expects at this speed, in the same words
  /// (empty without analyses.analytic).
  std::string expected_regime;
  long steps = 0, rejected_steps = 0;
  double wall_s = 0;
  std::vector<SeriesPoint> series;
  std::vector<TrackPoint> track;
};

}  // namespace studyrun::transient
