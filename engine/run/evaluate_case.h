#pragma once
// Runs the analyses a study asks for on one case. Never throws: a failure
// (invalid model, numerical breakdown) comes back as a failed CaseResult with
// its reason, so the study goes on. The rotor is reduced to its modal
// description once, and that one description feeds both analyses.
#include <atomic>

#include "engine/results/case_result.h"
#include "engine/study/study.h"

namespace studyrun::run {

/// The transient settings of one run started from the analytic solution
/// `a` of its case (initial.from: analytic): on the steady whip orbit above
/// the whip onset, on the rolling orbit inside the first band's speeds
/// (Omega = omega r / C_r, or omega r / (C_r + delta) when `a` was computed
/// with contact_compliance), else the given start.
transient::TransientConfig AnalyticStart(const transient::TransientConfig& given, const analytic::AnalyticCaseResult& a,
                                         const model::Model& m, const model::ModalRotor& rotor, double speed_rpm);

/// The transient settings of one case: the study's, with the case's values of
/// any swept start setting.
transient::TransientConfig CaseTransientConfig(const study::Study& study, const model::CaseValues& values);

/// `validated`: the values passed ValidateParameters already (a planned case).
/// `stop` (Ctrl-C) ends its transient runs at once: the result is then
/// Interrupted(), unfinished, and must not be stored.
results::CaseResult EvaluateCase(const study::Study& study, const model::CaseValues& values, bool validated = false,
                                 const std::atomic<bool>* stop = nullptr);

}  // namespace studyrun::run
