#pragma once
// One transient run: a case at one running speed, integrated from the
// contract's initial state, post-processed over the settled window into the
// observed precession, slip, contact and regime.
#include <atomic>
#include <vector>

#include "engine/model/model.h"
#include "engine/transient/config.h"
#include "engine/transient/rub_system.h"
#include "engine/transient/run_result.h"

namespace studyrun::transient {

/// Contract rules: no contact in the window; contact_fraction < 0.99; full
/// contact forward; full contact backward with slip_ratio < 0.05 (rolling) or
/// >= 0.05 (slipping).
Regime ClassifyRegime(double contact_fraction, double precession_hz, double slip_ratio);

/// The regime of a run with several contacts, from its contacts' regimes:
/// the most severe of them, in the order backward_whip, backward_whirl,
/// forward_rub, partial_rub, no_contact (a run whips when any contact whips,
/// whirls when none whips and one whirls, ...). Returns the first contact
/// (0-based) with that regime: the run's statistics are that contact's.
size_t DecidingContact(const std::vector<ContactRunResult>& contacts);

/// Full-contact threshold of the regime rules, and the slip ratio that
/// separates whirl (rolling) from whip.
inline constexpr double kFullContactFraction = 0.99;
inline constexpr double kWhirlSlipRatio = 0.05;
/// A motion whose contact distance exceeds this many clearances has diverged.
inline constexpr double kDivergenceClearances = 50;

/// What a run at one speed demands, estimated before it runs (for `plan`).
struct RunEstimate {
  double fastest_hz = 0;      ///< fastest motion the steps must resolve
  double expected_steps = 0;  ///< at least duration / max_step
  double precession_hz = 0;   ///< slowest expected precession: min(rolling, lowest natural frequency)
  double window_s = 0;        ///< settled window, duration_s (1 - settle_fraction)
  bool rolling_limits = false;  ///< the rolling precession (the speed) is the slower of the two
  double window_periods() const { return window_s * precession_hz; }
};
RunEstimate EstimateRun(const RubModel& model, const TransientConfig& config, double speed_rpm);

/// A settled window must hold at least this many periods of the expected
/// precession for its precession, slip and regime to mean anything.
inline constexpr double kMinWindowPeriods = 1;

/// Never throws: a failure (invalid model for the transient, divergence,
/// integrator breakdown) is returned as a failed run with its reason. When
/// `stop` is set (before or during the run) the run ends within a few
/// integration steps, failed and `interrupted`: not a result, never to be stored.
TransientRunResult SimulateRun(const RubModel& model, const TransientConfig& config, double speed_rpm,
                               const std::atomic<bool>* stop = nullptr);
/// The same for a model not yet reduced to its modes (reduces it first).
TransientRunResult SimulateRun(const model::Model& model, const TransientConfig& config, double speed_rpm,
                               const std::atomic<bool>* stop = nullptr);

}  // namespace studyrun::transient
