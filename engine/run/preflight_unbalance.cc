// The unbalance response's part of the pre-flight: every unbalance and probe
// of analyses.unbalance sits on each case's rotor (0 <= location <= its
// length), and a Jeffcott rotor, one point, takes them without a location.
// Without one, a beam's or finite-element rotor's unbalance sits at its
// rotor.imbalance_location and a probe at its contact.
// Refused with the record's own file:line:col, before anything is written.
#include <fmt/format.h>

#include "engine/model/model.h"
#include "engine/run/preflight_contribution.h"

namespace studyrun::run::preflight {

namespace {

double RotorLength(const model::Rotor& r) {
  if (const auto* fe = r.As<model::FiniteElementRotor>()) return fe->Length();
  if (const auto* beam = r.As<model::UniformBeamRotor>()) return beam->length;
  return 0;
}

class Locations final : public Contribution {
 public:
  size_t Cases(const study::Plan& plan) const override { return plan.study().unbalance ? plan.size() : 0; }

  void Look(const study::Plan& plan, const CaseView& c, Findings& f) override {
    const study::Study& s = plan.study();
    const model::Model* m = nullptr;
    try {
      m = &c.built();
    } catch (const std::exception&) {
      return;  // an invalid model is the model's refusal
    }
    const bool jeffcott = m->rotor.As<model::JeffcottRotor>() != nullptr;
    const double length = RotorLength(m->rotor);
    auto check = [&](const std::string& list, size_t i, const std::optional<double>& z) {
      const std::string here = fmt::format("analyses.unbalance.{}[{}]", list, i);
      if (jeffcott && z)
        f.Refuse({s.file, s.SettingMark(here + ".location"), here + ".location",
                  "a Jeffcott rotor is one point: give no location"},
                 here + "jeffcott");
      else if (!jeffcott && z && *z > length * (1 + 1e-9))
        f.Refuse({s.file, s.SettingMark(here + ".location"), here + ".location",
                  fmt::format("{:g} m is off the rotor of case {} (0 to {:g} m)", *z, c.index() + 1, length)},
                 here + "off");
    };
    for (size_t i = 0; i < s.unbalance->unbalances.size(); ++i) check("unbalances", i, s.unbalance->unbalances[i].location);
    for (size_t i = 0; i < s.unbalance->probes.size(); ++i) check("probes", i, s.unbalance->probes[i].location);
  }
};

}  // namespace

std::unique_ptr<Contribution> UnbalanceLocations() { return std::make_unique<Locations>(); }

}  // namespace studyrun::run::preflight
