#pragma once
// A study as read from its file: the base model, the analyses to run and the
// sweep axes. Reading validates every key and value (see study_reader.h).
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/parameters.h"
#include "engine/study/diagnostics.h"

namespace studyrun::study {

/// Most cases a study may plan (refused at read time, before any list is expanded).
inline constexpr size_t kMaxCases = 100'000'000;
/// Most time-history points stored per transient run (analyses.transient.store_series).
inline constexpr int kMaxSeriesPoints = 100'000;

struct AnalyticConfig {
  double max_frequency_hz = 50;  ///< upper end of the precession sweep [Hz], > 0
  int curve_points = 0;          ///< samples of mu*(Omega) stored per case (0 = none)
  std::vector<double> synchronous_speeds_rpm;  ///< speeds for Black's synchronous rub (Eqs. 4-7)
};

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

struct SweepAxis {
  size_t parameter;                          ///< index into model::ModelParameters()
  std::vector<model::ParameterValue> values;
  SourceMark mark;                           ///< where the axis is written
};

struct Study {
  std::string file;         ///< path as given
  std::string text;         ///< the file's full text (stored with the run)
  std::string name;         ///< [a-z0-9_-]+
  std::string description;
  model::ParameterSet base;                  ///< model parameters outside the sweep
  std::vector<std::optional<SourceMark>> base_marks;  ///< where each was written
  std::array<SourceMark, 4> section_marks{};  ///< model, rotor, stator, contact (for missing keys)
  std::optional<AnalyticConfig> analytic;
  std::optional<TransientConfig> transient;
  std::vector<SweepAxis> grid;               ///< Cartesian product, in file order
  std::vector<SweepAxis> zip;                ///< equal lengths, varied together
  /// Where each analysis setting is written, by key path ("analyses.transient.duration_s").
  std::map<std::string, SourceMark> setting_marks;
  /// Mark of a setting, or of its analysis section when it is not written.
  SourceMark SettingMark(const std::string& key) const;
};

}  // namespace studyrun::study
