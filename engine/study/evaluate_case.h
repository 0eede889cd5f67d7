#pragma once
// Runs the analyses a study asks for on one case. Never throws: a failure
// (invalid model, numerical breakdown) comes back as a failed CaseResult with
// its reason, so the study goes on.
#include "engine/study/case_result.h"
#include "engine/study/study.h"

namespace studyrun::study {

CaseResult EvaluateCase(const Study& study, const model::ParameterSet& values);

/// The analytic part alone (throws on an invalid model).
AnalyticCaseResult EvaluateAnalytic(const AnalyticConfig& config, const model::Model& model);

}  // namespace studyrun::study
