#include "engine/run/touch_advice.h"

#include <cmath>

#include <fmt/format.h>

#include "engine/analytic/receptance.h"
#include "engine/common/units.h"
#include "engine/model/modal_rotor.h"

namespace studyrun::run {

std::optional<double> ImbalanceToTouch(const model::Model& m, double speed_rpm) {
  const analytic::Receptance s(model::MakeModalRotor(m.rotor), m.stator, m.contact.clearance / m.rotor.radius);
  const double w = RpmToRadS(speed_rpm);
  const double reach = std::abs(s.RotorCross(w)) * w * w;  // |Z_r(b)| per kg m of imbalance
  if (!(reach > 0) || !std::isfinite(reach)) return std::nullopt;
  return m.contact.clearance / reach;
}

std::string NoContactNote(const study::Plan& plan, size_t runs) {
  const auto& t = *plan.study().transient;
  std::string started;
  if (t.initial_from_analytic)
    started = "runs outside the analytic model's bands and whip start as the default does, ";
  const double e = t.initial_eccentricity;
  started += e > 1 ? fmt::format("started just touching (|Z_r(b)| = {:g} C_r) and at rest radially, the rotor bounced off "
                                 "the stator and nothing brought it back",
                                 e)
                   : fmt::format("started inside the clearance (|Z_r(b)| = {:g} C_r), the rotor never reached the stator", e);
  std::string imbalance;
  try {
    model::CaseValues v;
    plan.CaseInto(0, v);
    const model::Model m = model::BuildModel(v.model);
    const auto& speeds = t.speed_profile ? std::vector<double>{t.speed_profile->from_rpm, t.speed_profile->to_rpm} : t.speeds_rpm;
    std::optional<double> least;
    double at = 0;
    for (double rpm : speeds)
      if (const auto need = ImbalanceToTouch(m, rpm); need && (!least || *need < *least)) {
        least = need;
        at = rpm;
      }
    if (least)
      imbalance = fmt::format("; or an imbalance: case 1 touches at {:g} rpm from model.rotor.imbalance = {:.3g} kg m "
                              "(its free response then reaches C_r){}",
                              at, *least, m.rotor.imbalance > 0 ? fmt::format(", it has {:.3g}", m.rotor.imbalance) : "");
  } catch (const std::exception&) {
  }
  return fmt::format(
      "note: none of the {} transient run{} reached contact in its settled window: {}. What would touch: a radial impact "
      "(analyses.transient.initial: {{impact_velocity: 0.5}}, m/s into the stator){}{}\n",
      runs, runs == 1 ? "" : "s", started,
      t.initial_from_analytic ? "" : "; a start on the analytic whirl or whip orbit (initial: {from: analytic})", imbalance);
}

}  // namespace studyrun::run
