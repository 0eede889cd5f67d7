#include "engine/run/preflight.h"

#include <algorithm>

#include "engine/analytic/analysis.h"
#include "engine/common/units.h"
#include "engine/model/bearing_coefficients.h"
#include "engine/model/two_plane.h"
#include "engine/run/preflight_contribution.h"

namespace studyrun::run {

namespace preflight {

const model::Model& CaseView::built() const {
  if (!built_) built_ = model::BuildModel(values_.model);
  return *built_;
}

const model::ModalRotor& CaseView::rotor() const {
  if (!rotor_) rotor_ = model::MakeModalRotor(built().rotor);
  return *rotor_;
}

}  // namespace preflight

namespace {
// Refusals reported at most (the first cases' distinct issues tell enough).
constexpr size_t kMaxReportedCaseIssues = 20;
}  // namespace

PreflightReport Preflight(const study::Plan& plan) {
  std::vector<std::unique_ptr<preflight::Contribution>> contributions;
  contributions.push_back(preflight::ModelPlausibility());
  contributions.push_back(preflight::AnalyticCoverage());
  contributions.push_back(preflight::TransientLimits());
  contributions.push_back(preflight::ModalCost());
  contributions.push_back(preflight::UnbalanceLocations());
  contributions.push_back(preflight::AnisotropicSupports());
  contributions.push_back(preflight::OneContactAnalyses());
  size_t cases = 0;
  for (const auto& c : contributions) cases = std::max(cases, c->Cases(plan));
  preflight::Findings findings;
  model::CaseValues values;
  // Case by case, every contribution in turn: the warnings come in the order
  // the cases show them.
  for (size_t i = 0; i < cases && findings.refusals().size() < kMaxReportedCaseIssues; ++i) {
    plan.CaseInto(i, values);
    const preflight::CaseView view(plan, i, values);
    for (const auto& c : contributions)
      if (i < c->Cases(plan)) c->Look(plan, view, findings);
  }
  if (!findings.refusals().empty()) throw study::InputError(std::move(findings.refusals()));
  for (const auto& c : contributions) c->Finish(plan, findings);
  return {std::move(findings.warnings())};
}

FirstCase DescribeFirstCase(const study::Plan& plan) {
  FirstCase out;
  if (plan.size() == 0) return out;
  const model::CaseValues values = plan.Case(0);
  const preflight::CaseView view(plan, 0, values);
  for (const auto& mode : view.rotor().modes) out.natural_frequencies_hz.push_back(mode.natural_frequency / kTwoPi);
  if (const auto* fe = view.built().rotor.As<model::FiniteElementRotor>(); fe && !model::HasIsotropicSupports(*fe)) {
    // The one-plane modes hold each support's mean direct stiffness only.
    out.two_plane = true;
    std::vector<double> hz;
    for (const auto& mode : model::TwoPlaneRotor(*fe).WhirlModes(0, fe->modes)) hz.push_back(mode.frequency_hz);
    std::sort(hz.begin(), hz.end());
    if (hz.size() > out.natural_frequencies_hz.size()) hz.resize(out.natural_frequencies_hz.size());
    out.natural_frequencies_hz = hz;
  }
  const auto& analytic = plan.study().analytic;
  if (analytic) {
    out.sweep_derived = !(analytic->max_frequency_hz > 0);
    out.sweep_hz = out.sweep_derived ? analytic::DerivedMaxFrequencyHz(view.rotor(), view.built().stator)
                                     : analytic->max_frequency_hz;
  }
  return out;
}

}  // namespace studyrun::run
