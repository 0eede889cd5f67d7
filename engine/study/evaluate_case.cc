#include "engine/study/evaluate_case.h"

#include <chrono>
#include <cmath>
#include <exception>

#include "engine/analytic/receptance.h"
#include "engine/model/modal_rotor.h"

namespace studyrun::study {

AnalyticCaseResult EvaluateAnalytic(const AnalyticConfig& config, const model::Model& m) {
  AnalyticCaseResult out;
  out.max_frequency_hz = config.max_frequency_hz;
  out.clearance = m.contact.clearance;
  out.radius = m.rotor.radius;
  const analytic::Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  out.whirl = analytic::AnalyzeWhirl(s, m.contact.friction, config.max_frequency_hz);
  for (int i = 1; i <= config.curve_points; ++i) {
    const double f = config.max_frequency_hz * i / config.curve_points;
    const auto v = s.Backward(2 * M_PI * f);
    out.curve.push_back({f, v.real() != 0 ? -v.imag() / v.real() : NAN, v.real(), v.imag()});
  }
  return out;
}

CaseResult EvaluateCase(const Study& study, const model::ParameterSet& values) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult r;
  try {
    const model::Model m = model::BuildModel(values);
    if (study.analytic) r.analytic = EvaluateAnalytic(*study.analytic, m);
  } catch (const std::exception& e) {
    r.failed = true;
    r.error = e.what();
  }
  r.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace studyrun::study
