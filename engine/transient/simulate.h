#pragma once
// One transient run: a case at one running speed, integrated from the
// contract's initial state, post-processed over the settled window into the
// observed precession, slip, contact and regime.
#include "engine/model/model.h"
#include "engine/study/case_result.h"
#include "engine/study/study.h"

namespace studyrun::transient {

/// Contract regime names.
inline constexpr const char* kNoContact = "no_contact";
inline constexpr const char* kPartialRub = "partial_rub";
inline constexpr const char* kForwardRub = "forward_rub";
inline constexpr const char* kBackwardWhirl = "backward_whirl";
inline constexpr const char* kBackwardWhip = "backward_whip";
inline constexpr const char* kFailed = "failed";

/// Contract rules: no contact in the window; contact_fraction < 0.99; full
/// contact forward; full contact backward with slip_ratio < 0.05 (rolling) or
/// >= 0.05 (slipping).
const char* ClassifyRegime(double contact_fraction, double precession_hz, double slip_ratio);

/// Full-contact threshold of the regime rules, and the slip ratio that
/// separates whirl (rolling) from whip.
inline constexpr double kFullContactFraction = 0.99;
inline constexpr double kWhirlSlipRatio = 0.05;
/// A motion whose contact distance exceeds this many clearances has diverged.
inline constexpr double kDivergenceClearances = 50;

/// Never throws: a failure (invalid model for the transient, divergence,
/// integrator breakdown) is returned as a failed run with its reason.
study::TransientRunResult SimulateRun(const model::Model& model, const study::TransientConfig& config, double speed_rpm);

}  // namespace studyrun::transient
