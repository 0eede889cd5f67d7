// The model's part of the pre-flight: values that are valid but implausible,
// the usual slips of a new user (millimetres typed as metres, a contact
// softer than its stator). Warned, never refused; the first 2000 cases are
// looked at.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/run/preflight_contribution.h"

namespace studyrun::run::preflight {

namespace {

double Real(const model::ParameterValue& v) { return std::holds_alternative<double>(v) ? std::get<double>(v) : NAN; }

class Plausibility final : public Contribution {
 public:
  size_t Cases(const study::Plan& plan) const override { return std::min<size_t>(plan.size(), 2000); }

  void Look(const study::Plan&, const CaseView& c, Findings& f) override {
    static const size_t clearance = model::ParameterIndex("contact.clearance"),
                        radius = model::ParameterIndex("rotor.radius"),
                        contact_k = model::ParameterIndex("contact.stiffness"),
                        law = model::ParameterIndex("contact.law"),
                        stator_k = model::ParameterIndex("stator.stiffness"),
                        zeta = model::ParameterIndex("rotor.damping_ratio");
    const model::ParameterSet& v = c.values();
    const double cr = Real(v[clearance]), r = Real(v[radius]);
    if (cr > 0.1 * r)
      f.Warn("clearance", fmt::format("model.contact.clearance = {:g} m is {:.0f} % of model.rotor.radius = {:g} m; "
                                      "machines rarely exceed 10 % (the paper's simple shaft has 50 % by design): "
                                      "millimetres typed as metres? (study files are SI: m, kg, s)",
                                      cr, 100 * cr / r, r));
    if (std::get<std::string>(v[law]) == "linear" && Real(v[contact_k]) < Real(v[stator_k]))
      f.Warn("contact", fmt::format("model.contact.stiffness = {:g} N/m is below model.stator.stiffness = {:g} N/m: "
                                    "the contact spring, not the stator, then sets the whirl frequencies",
                                    Real(v[contact_k]), Real(v[stator_k])));
    double largest_zeta = 0;
    if (const auto* z = std::get_if<double>(&v[zeta])) largest_zeta = *z;
    if (const auto* l = std::get_if<std::vector<double>>(&v[zeta]))
      for (double z : *l) largest_zeta = std::max(largest_zeta, z);
    if (largest_zeta > 0.3)
      f.Warn("zeta", fmt::format("model.rotor.damping_ratio {:g} is above 0.3: rotor modes are rarely damped that "
                                 "much (a percentage typed as a fraction?)",
                                 largest_zeta));
  }
};

}  // namespace

std::unique_ptr<Contribution> ModelPlausibility() { return std::make_unique<Plausibility>(); }

}  // namespace studyrun::run::preflight
