#include "engine/transient/simulate.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <exception>

#include <fmt/format.h>

#include "engine/common/units.h"
#include "engine/model/stator_description.h"
#include "engine/transient/dormand_prince.h"
#include "engine/transient/spectrum.h"

namespace studyrun::transient {

int TransientConfig::SeriesPoints() const {
  if (!series_rate_hz) return store_series;
  return static_cast<int>(std::min(1e5, std::ceil(*series_rate_hz * duration_s)));
}

namespace {

// Uniform samples of e(t) over the settled window for the full spectrum.
constexpr size_t kSpectrumSamples = 8192;
// Precession-track windows of a run whose speed varies, when not set.
constexpr int kAutomaticTrackWindows = 100;
// Steps resolve the fastest motion: at most this fraction of its period.
constexpr double kStepsPerPeriod = 20;

double WrapAngle(double a) { return std::remainder(a, kTwoPi); }

// Time-weighted statistics over the settled window, from the accepted steps.
class WindowStatistics {
 public:
  WindowStatistics(const RubSystem& system, const TransientConfig& config)
      : system_(system), start_(config.settle_fraction * config.duration_s), duration_(config.duration_s), config_(config) {
    samples_.reserve(kSpectrumSamples);
    sample_dt_ = (duration_ - start_) / kSpectrumSamples;
    if (config.SeriesPoints() > 0) series_dt_ = duration_ / config.SeriesPoints();
  }

  /// Time-resolved precession over the whole run, in `windows` windows.
  void EnableTrack(int windows) { track_.assign(static_cast<size_t>(windows), TrackSums{}); }

  void Begin(const State& y0) {
    previous_ = system_.Contact(y0);
    previous_t_ = 0;
    if (config_.SeriesPoints() > 0) Record(0, previous_);
  }

  // Called on every accepted step: accumulate over [max(t0, start), t1].
  std::string Step(const DenseStep& dense, const State& y) {
    const double t1 = dense.t0 + dense.h;
    const ContactState now = system_.Contact(y);
    if (!(now.distance < kDivergenceClearances * system_.clearance()) || !std::isfinite(now.distance))
      return fmt::format("the motion diverged: |Z_r - Z_s| reached {:.3g} clearances at t = {:.4g} s",
                         now.distance / system_.clearance(), t1);
    if (!track_.empty()) {
      auto& w = track_[std::min(track_.size() - 1, static_cast<size_t>(t1 / duration_ * static_cast<double>(track_.size())))];
      const double dt = t1 - previous_t_;
      w.time += dt;
      w.angle += WrapAngle(std::arg(now.relative) - std::arg(previous_.relative));
      w.speed += dt * 0.5 * (previous_.speed + now.speed);
      w.normal_force += dt * 0.5 * (previous_.normal_force + now.normal_force);
      if (previous_.penetration > 0) w.contact += dt;
    }
    const double a = std::max(previous_t_, start_);
    if (t1 > a) {
      const double w = t1 - a;
      window_ += w;
      if (previous_.penetration > 0) contact_time_ += w;  // a step holds one contact state
      eccentricity_ += w * 0.5 * (previous_.distance + now.distance);
      normal_force_ += w * 0.5 * (previous_.normal_force + now.normal_force);
      slip_ += w * 0.5 * (Slip(previous_) + Slip(now));
      if (previous_t_ >= start_) {
        angle_ += WrapAngle(std::arg(now.relative) - std::arg(previous_.relative));
      } else {  // the step that crosses the window start: the part inside it
        State y_start;
        dense.Eval((start_ - dense.t0) / dense.h, y_start);
        angle_ += WrapAngle(std::arg(now.relative) - std::arg(system_.Contact(y_start).relative));
      }
      peak_normal_force_ = std::max(peak_normal_force_, now.normal_force);
    }
    // Uniform samples for the spectrum and the stored series (dense output).
    State ys;
    while (samples_.size() < kSpectrumSamples) {
      const double ts = start_ + (static_cast<double>(samples_.size()) + 0.5) * sample_dt_;
      if (ts > t1) break;
      dense.Eval((ts - dense.t0) / dense.h, ys);
      samples_.push_back(system_.Contact(ys).relative);
    }
    while (series_dt_ > 0 && series_.size() < static_cast<size_t>(config_.SeriesPoints())) {
      const double ts = static_cast<double>(series_.size()) * series_dt_;
      if (ts > t1) break;
      dense.Eval((ts - dense.t0) / dense.h, ys);
      Record(ts, system_.Contact(ys));
    }
    previous_ = now;
    previous_t_ = t1;
    end_speed_ = now.speed;
    return {};
  }

  void Finish(TransientRunResult& r) const {
    const double window = std::max(window_, 1e-300);
    r.contact_fraction = contact_time_ / window;
    r.mean_eccentricity = eccentricity_ / window / system_.clearance();
    r.mean_normal_force_n = normal_force_ / window;
    r.peak_normal_force_n = peak_normal_force_;
    r.slip_ratio = slip_ / window;
    r.precession_hz = angle_ / (kTwoPi * window);
    const auto peaks = FindFullSpectrumPeaks(samples_, 1.0 / sample_dt_);
    r.spectrum_forward_hz = peaks.forward_hz;
    r.spectrum_backward_hz = peaks.backward_hz;
    r.dominant_hz = peaks.dominant_hz();
    r.end_speed_rpm = end_speed_ / kRpmToRadS;
    r.regime = contact_time_ > 0 ? ClassifyRegime(r.contact_fraction, r.precession_hz, r.slip_ratio) : Regime::kNoContact;
    if (r.regime == Regime::kNoContact) {
      // Without contact in the window the mean precession and slip are those
      // of a decaying free vibration, which read like whirl: not defined (NULL).
      r.precession_hz = r.slip_ratio = std::numeric_limits<double>::quiet_NaN();
    }
    r.series = series_;
    const double window_length = duration_ / static_cast<double>(std::max<size_t>(1, track_.size()));
    for (size_t i = 0; i < track_.size(); ++i) {
      const auto& w = track_[i];
      if (w.time <= 0) continue;
      r.track.push_back({(static_cast<double>(i) + 0.5) * window_length, w.speed / w.time / kRpmToRadS,
                         w.angle / (kTwoPi * w.time), w.contact / w.time, w.normal_force / w.time});
    }
  }

 private:
  double Slip(const ContactState& c) const {
    const double surface = c.speed * system_.radius();
    return surface != 0 ? c.slip_velocity / surface : 0;
  }
  void Record(double t, const ContactState& c) {
    series_.push_back({t, c.rotor.real(), c.rotor.imag(), c.stator.real(), c.stator.imag(), c.normal_force, c.slip_velocity,
                       c.speed / kRpmToRadS});
  }

  const RubSystem& system_;
  double start_, duration_;
  const TransientConfig& config_;
  ContactState previous_;
  double previous_t_ = 0;
  double window_ = 0, contact_time_ = 0, eccentricity_ = 0, normal_force_ = 0, slip_ = 0, angle_ = 0;
  double peak_normal_force_ = 0, end_speed_ = 0;
  std::vector<std::complex<double>> samples_;
  double sample_dt_ = 0, series_dt_ = 0;
  std::vector<SeriesPoint> series_;
  struct TrackSums {
    double time = 0, angle = 0, speed = 0, normal_force = 0, contact = 0;
  };
  std::vector<TrackSums> track_;
};

// The fastest motion to resolve [Hz]: modes, stator, the rolling precession
// and the contact oscillation of the stiffest spring on the lightest mass.
double FastestFrequencyHz(const RubModel& m, double speed_rad_s) {
  double f = 0;
  for (const auto& mode : m.rotor.modes) f = std::max(f, mode.natural_frequency / (kTwoPi));
  for (double w : model::StatorNaturalFrequencies(m.stator)) f = std::max(f, w / kTwoPi);
  f = std::max(f, speed_rad_s * m.drive.radius / m.contact.clearance / (kTwoPi));
  return f;
}

double TopSpeedRadS(const TransientConfig& config, double speed_rpm) {
  return config.speed_profile ? std::max(config.speed_profile->from_rpm, config.speed_profile->to_rpm) * kRpmToRadS
                              : speed_rpm * kRpmToRadS;
}

double MaxStep(const RubModel& m, const TransientConfig& config, double speed_rpm) {
  return std::min(config.duration_s / 100, 1.0 / (kStepsPerPeriod * FastestFrequencyHz(m, TopSpeedRadS(config, speed_rpm))));
}

}  // namespace

RunEstimate EstimateRun(const RubModel& m, const TransientConfig& config, double speed_rpm) {
  RunEstimate e;
  const double speed = TopSpeedRadS(config, speed_rpm);
  e.fastest_hz = FastestFrequencyHz(m, speed);
  e.expected_steps = config.duration_s / MaxStep(m, config, speed_rpm);
  double lowest = HUGE_VAL;
  for (const auto& mode : m.rotor.modes) lowest = std::min(lowest, mode.natural_frequency / (kTwoPi));
  for (double w : model::StatorNaturalFrequencies(m.stator)) lowest = std::min(lowest, w / kTwoPi);
  const double rolling = speed * m.drive.radius / m.contact.clearance / (kTwoPi);
  e.rolling_limits = rolling < lowest;
  e.precession_hz = std::min(rolling, lowest);
  e.window_s = config.duration_s * (1 - config.settle_fraction);
  return e;
}

Regime ClassifyRegime(double contact_fraction, double precession_hz, double slip_ratio) {
  if (contact_fraction < kFullContactFraction) return Regime::kPartialRub;
  if (precession_hz > 0) return Regime::kForwardRub;
  return slip_ratio < kWhirlSlipRatio ? Regime::kBackwardWhirl : Regime::kBackwardWhip;
}

TransientRunResult SimulateRun(const model::Model& m, const TransientConfig& config, double speed_rpm,
                               const std::atomic<bool>* stop) {
  try {
    return SimulateRun(MakeRubModel(m, model::MakeModalRotor(m.rotor)), config, speed_rpm, stop);
  } catch (const std::exception& e) {
    TransientRunResult r;
    r.speed_rpm = speed_rpm;
    r.failed = true;
    r.error = e.what();
    return r;
  }
}

TransientRunResult SimulateRun(const RubModel& m, const TransientConfig& config, double speed_rpm,
                               const std::atomic<bool>* stop) {
  const auto wall_start = std::chrono::steady_clock::now();
  TransientRunResult r;
  r.speed_rpm = speed_rpm;
  if (stop && stop->load()) {  // a run not yet started when the stop came
    r.failed = r.interrupted = true;
    r.error = "interrupted before it started";
    return r;
  }
  try {
    SpeedSchedule speed;
    speed.start_rad_s = speed_rpm * kRpmToRadS;
    if (config.speed_profile)
      speed.ramp_rad_s2 = (config.speed_profile->to_rpm - config.speed_profile->from_rpm) * kRpmToRadS / config.duration_s;
    speed.free_spin = m.drive.polar_inertia > 0;
    const RubSystem system(m, speed);
    IntegratorOptions options;
    options.relative_tolerance = config.relative_tolerance;
    options.absolute_scale = system.ErrorScale(config.absolute_tolerance);
    options.max_step = MaxStep(m, config, speed_rpm);
    options.initial_step = options.max_step * 1e-3;
    options.stop = stop;
    const State y0 = config.orbit_start ? system.OrbitState(*config.orbit_start)
                                        : system.InitialState(config.initial_eccentricity, config.initial_precession_hz,
                                                              config.initial_impact_velocity.value_or(0.0));
    WindowStatistics stats(system, config);
    const bool speed_varies = config.speed_profile || speed.free_spin;
    const int track = config.track_windows >= 0 ? config.track_windows : (speed_varies ? kAutomaticTrackWindows : 0);
    if (track > 0) stats.EnableTrack(track);
    stats.Begin(y0);
    auto observer = [&](const DenseStep& dense, const State& y) { return stats.Step(dense, y); };
    const IntegrationOutcome outcome = IntegrateDormandPrince(system, y0, 0.0, config.duration_s, options, observer);
    r.steps = outcome.steps;
    r.rejected_steps = outcome.rejected;
    if (!outcome.ok) {
      r.failed = true;
      r.interrupted = outcome.interrupted;
      r.error = outcome.error;
      r.regime = Regime::kFailed;
    } else {
      stats.Finish(r);
    }
  } catch (const std::exception& e) {
    r.failed = true;
    r.error = e.what();
    r.regime = Regime::kFailed;
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace studyrun::transient
