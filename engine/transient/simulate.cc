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

// Time-weighted statistics over the settled window, from the accepted steps,
// at every contact (each its own sums, read from its own kinematics); the
// series and the precession track follow contact 1.
class WindowStatistics {
 public:
  WindowStatistics(const RubSystem& system, const TransientConfig& config)
      : system_(system), start_(config.settle_fraction * config.duration_s), duration_(config.duration_s), config_(config),
        contacts_(static_cast<size_t>(system.contacts())), previous_(contacts_), now_(contacts_), sums_(contacts_) {
    for (auto& sums : sums_) sums.samples.reserve(kSpectrumSamples);
    sample_dt_ = (duration_ - start_) / kSpectrumSamples;
    if (config.SeriesPoints() > 0) series_dt_ = duration_ / config.SeriesPoints();
  }

  /// Time-resolved precession over the whole run, in `windows` windows.
  void EnableTrack(int windows) { track_.assign(static_cast<size_t>(windows), TrackSums{}); }

  void Begin(const State& y0) {
    for (size_t k = 0; k < contacts_; ++k) previous_[k] = system_.ContactAt(y0, static_cast<int>(k));
    previous_t_ = 0;
    if (config_.SeriesPoints() > 0) Record(0, previous_[0]);
  }

  // Called on every accepted step: accumulate over [max(t0, start), t1].
  std::string Step(const DenseStep& dense, const State& y) {
    const double t1 = dense.t0 + dense.h;
    for (size_t k = 0; k < contacts_; ++k) {
      const ContactState& now = now_[k] = system_.ContactAt(y, static_cast<int>(k));
      const double clearance = system_.clearance(static_cast<int>(k));
      if (!(now.distance < kDivergenceClearances * clearance) || !std::isfinite(now.distance))
        return fmt::format("the motion diverged: |Z_r - Z_s| reached {:.3g} clearances{} at t = {:.4g} s",
                           now.distance / clearance, contacts_ > 1 ? fmt::format(" at contact {}", k + 1) : "", t1);
    }
    if (!track_.empty()) {
      const ContactState &now = now_[0], &previous = previous_[0];
      auto& w = track_[std::min(track_.size() - 1, static_cast<size_t>(t1 / duration_ * static_cast<double>(track_.size())))];
      const double dt = t1 - previous_t_;
      w.time += dt;
      w.angle += WrapAngle(std::arg(now.relative) - std::arg(previous.relative));
      w.speed += dt * 0.5 * (previous.speed + now.speed);
      w.normal_force += dt * 0.5 * (previous.normal_force + now.normal_force);
      if (previous.penetration > 0) w.contact += dt;
    }
    const double a = std::max(previous_t_, start_);
    if (t1 > a) {
      const double w = t1 - a;
      window_ += w;
      State y_start;  // the step that crosses the window start: its angles from there
      if (previous_t_ < start_) dense.Eval((start_ - dense.t0) / dense.h, y_start);
      for (size_t k = 0; k < contacts_; ++k) {
        const ContactState &previous = previous_[k], &now = now_[k];
        ContactSums& c = sums_[k];
        const int kk = static_cast<int>(k);
        if (previous.penetration > 0) c.contact_time += w;  // a step holds one contact state
        c.eccentricity += w * 0.5 * (previous.distance + now.distance);
        c.normal_force += w * 0.5 * (previous.normal_force + now.normal_force);
        c.slip += w * 0.5 * (Slip(previous, kk) + Slip(now, kk));
        if (previous_t_ >= start_)
          c.angle += WrapAngle(std::arg(now.relative) - std::arg(previous.relative));
        else  // the part inside the window
          c.angle += WrapAngle(std::arg(now.relative) - std::arg(system_.ContactAt(y_start, kk).relative));
        c.peak_normal_force = std::max(c.peak_normal_force, now.normal_force);
      }
    }
    // Uniform samples for the spectrum and the stored series (dense output).
    State ys;
    while (samples_ < kSpectrumSamples) {
      const double ts = start_ + (static_cast<double>(samples_) + 0.5) * sample_dt_;
      if (ts > t1) break;
      dense.Eval((ts - dense.t0) / dense.h, ys);
      for (size_t k = 0; k < contacts_; ++k) sums_[k].samples.push_back(system_.ContactAt(ys, static_cast<int>(k)).relative);
      ++samples_;
    }
    while (series_dt_ > 0 && series_.size() < static_cast<size_t>(config_.SeriesPoints())) {
      const double ts = static_cast<double>(series_.size()) * series_dt_;
      if (ts > t1) break;
      dense.Eval((ts - dense.t0) / dense.h, ys);
      Record(ts, system_.Contact(ys));
    }
    previous_.swap(now_);
    previous_t_ = t1;
    end_speed_ = previous_[0].speed;
    return {};
  }

  void Finish(TransientRunResult& r) const {
    const double window = std::max(window_, 1e-300);
    for (size_t k = 0; k < contacts_; ++k) {
      const ContactSums& s = sums_[k];
      ContactRunResult c;
      c.contact_fraction = s.contact_time / window;
      c.mean_eccentricity = s.eccentricity / window / system_.clearance(static_cast<int>(k));
      c.mean_normal_force_n = s.normal_force / window;
      c.peak_normal_force_n = s.peak_normal_force;
      c.slip_ratio = s.slip / window;
      c.precession_hz = s.angle / (kTwoPi * window);
      const auto peaks = FindFullSpectrumPeaks(s.samples, 1.0 / sample_dt_);
      c.spectrum_forward_hz = peaks.forward_hz;
      c.spectrum_backward_hz = peaks.backward_hz;
      c.dominant_hz = peaks.dominant_hz();
      c.regime = s.contact_time > 0 ? ClassifyRegime(c.contact_fraction, c.precession_hz, c.slip_ratio) : Regime::kNoContact;
      if (c.regime == Regime::kNoContact) {
        // Without contact in the window the mean precession and slip are those
        // of a decaying free vibration, which read like whirl: not defined (NULL).
        c.precession_hz = c.slip_ratio = std::numeric_limits<double>::quiet_NaN();
      }
      r.contacts.push_back(c);
    }
    r.deciding_contact = contacts_ == 1 ? 0 : DecidingContact(r.contacts);
    const ContactRunResult& c = r.contacts[r.deciding_contact];
    r.regime = c.regime;
    r.contact_fraction = c.contact_fraction;
    r.mean_eccentricity = c.mean_eccentricity;
    r.mean_normal_force_n = c.mean_normal_force_n;
    r.peak_normal_force_n = c.peak_normal_force_n;
    r.slip_ratio = c.slip_ratio;
    r.precession_hz = c.precession_hz;
    r.spectrum_forward_hz = c.spectrum_forward_hz;
    r.spectrum_backward_hz = c.spectrum_backward_hz;
    r.dominant_hz = c.dominant_hz;
    r.end_speed_rpm = end_speed_ / kRpmToRadS;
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
  // One contact's sums over the window.
  struct ContactSums {
    double contact_time = 0, eccentricity = 0, normal_force = 0, slip = 0, angle = 0, peak_normal_force = 0;
    std::vector<std::complex<double>> samples;  // e_k(t), uniform, for its full spectrum
  };
  double Slip(const ContactState& c, int k) const {
    const double surface = c.speed * system_.radius(k);
    return surface != 0 ? c.slip_velocity / surface : 0;
  }
  void Record(double t, const ContactState& c) {
    series_.push_back({t, c.rotor.real(), c.rotor.imag(), c.stator.real(), c.stator.imag(), c.normal_force, c.slip_velocity,
                       c.speed / kRpmToRadS});
  }

  const RubSystem& system_;
  double start_, duration_;
  const TransientConfig& config_;
  size_t contacts_;
  std::vector<ContactState> previous_, now_;
  std::vector<ContactSums> sums_;
  double previous_t_ = 0;
  double window_ = 0, end_speed_ = 0;
  size_t samples_ = 0;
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
  for (const auto& site : m.more_contacts) {  // every contact's stator and rolling
    for (double w : model::StatorNaturalFrequencies(site.stator)) f = std::max(f, w / kTwoPi);
    f = std::max(f, speed_rad_s * site.radius / site.contact.clearance / (kTwoPi));
  }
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
  double rolling = speed * m.drive.radius / m.contact.clearance / (kTwoPi);
  for (const auto& site : m.more_contacts) {  // the slowest of every contact
    for (double w : model::StatorNaturalFrequencies(site.stator)) lowest = std::min(lowest, w / kTwoPi);
    rolling = std::min(rolling, speed * site.radius / site.contact.clearance / (kTwoPi));
  }
  e.rolling_limits = rolling < lowest;
  e.precession_hz = std::min(rolling, lowest);
  e.window_s = config.duration_s * (1 - config.settle_fraction);
  return e;
}

size_t DecidingContact(const std::vector<ContactRunResult>& contacts) {
  // Severity: the regimes a contact can have, least severe first.
  auto rank = [](Regime r) {
    switch (r) {
      case Regime::kNoContact: return 0;
      case Regime::kPartialRub: return 1;
      case Regime::kForwardRub: return 2;
      case Regime::kBackwardWhirl: return 3;
      case Regime::kBackwardWhip: return 4;
      case Regime::kFailed: break;
    }
    return -1;
  };
  size_t best = 0;
  for (size_t k = 1; k < contacts.size(); ++k)
    if (rank(contacts[k].regime) > rank(contacts[best].regime)) best = k;
  return best;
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
