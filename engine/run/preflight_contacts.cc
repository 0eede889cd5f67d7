// The several contacts' part of the pre-flight (contract section "Several
// contacts"). The analytic analysis reads every contact (contact_families.h);
// the transient handles every contact and refuses what it cannot run at a
// later contact (TransientContactProblem), more contacts than it keeps, and a
// start on one contact's analytic orbit.
#include <optional>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "engine/model/bearing_coefficients.h"
#include "engine/run/evaluate_case.h"
#include "engine/run/preflight_contribution.h"
#include "engine/transient/rub_system.h"

namespace studyrun::run::preflight {

namespace {

class SeveralContacts final : public Contribution {
 public:
  size_t Cases(const study::Plan& plan) const override {
    const study::Study& s = plan.study();
    return s.transient || s.analytic ? std::min<size_t>(plan.size(), 2000) : 0;
  }

  void Look(const study::Plan& plan, const CaseView& c, Findings& f) override {
    if (c.built().more_contacts.empty()) return;
    const study::Study& s = plan.study();
    if (s.transient) Transient(plan, c, f);
    // The families' receptance matrix between contacts (receptance_matrix.h)
    // is the one-plane rotor's: on anisotropic supports it would answer for
    // another machine.
    const auto* fe = c.built().rotor.As<model::FiniteElementRotor>();
    if (s.analytic && fe && !model::HasIsotropicCoefficients(*fe))
      f.Refuse({s.file, plan.MarkOf(model::ParameterIndex(model::kMoreContacts)), "model.contacts",
                fmt::format("lists {} contacts on anisotropic or cross-coupled supports: analyses.analytic's receptance "
                            "matrix between contacts holds isotropic supports only (one contact on these supports, or "
                            "analyses.transient, which holds both)",
                            c.built().more_contacts.size() + 1)},
               "contacts anisotropic");
  }

 private:
  static void Transient(const study::Plan& plan, const CaseView& c, Findings& f) {
    static const size_t more = model::ParameterIndex(model::kMoreContacts);
    const study::Study& s = plan.study();
    const auto& sites = model::ContactSites(c.built());
    if (sites.size() > static_cast<size_t>(transient::kMaxContacts))
      f.Refuse({s.file, plan.MarkOf(more), "model.contacts",
                fmt::format("lists {} contacts: analyses.transient keeps at most {}", sites.size(), transient::kMaxContacts)},
               "transient contacts");
    for (size_t k = 1; k < sites.size(); ++k)
      if (const std::string problem = transient::TransientContactProblem(sites[k], true); !problem.empty())
        f.Refuse({s.file, plan.MarkOf(more), fmt::format("model.contacts[{}].stator", k),
                  fmt::format("analyses.transient: {}{}", problem, plan.CaseContext(c.index(), c.case_values()))},
                 fmt::format("transient contact {}", k));
    const transient::TransientConfig config = CaseTransientConfig(s, c.case_values());
    if (!config.initial_from_analytic) StartInsideALaterContact(plan, c, config, sites, f);
    if (config.initial_from_analytic)
      f.Refuse({s.file, s.SettingMark("analyses.transient.initial.from"), "analyses.transient.initial.from",
                fmt::format("analytic starts on one contact's analytic orbit; the model lists {} contacts, whose "
                            "forces on a common orbit the one-contact analytic model does not give: start as default "
                            "(initial.eccentricity, precession_hz, impact_velocity)",
                            sites.size())},
               "transient initial.from");
  }

  // The start sets contact 1 at initial.eccentricity times its clearance;
  // every other contact sits where the starting mode puts it. A later contact
  // with a far smaller clearance would start deep inside its stator, and the
  // run would fail as a divergence: refused, with what to change.
  static void StartInsideALaterContact(const study::Plan& plan, const CaseView& c, const transient::TransientConfig& t,
                                       const std::vector<model::ContactSite>& sites, Findings& f) {
    const study::Study& s = plan.study();
    std::optional<transient::RubSystem> system;
    try {
      system.emplace(transient::MakeRubModel(c.built(), c.rotor()), transient::SpeedSchedule{});
    } catch (const std::invalid_argument&) {
      return;  // the case fails when run, with this reason
    }
    const transient::State y =
        system->InitialState(t.initial_eccentricity, t.initial_precession_hz, t.initial_impact_velocity.value_or(0));
    for (size_t k = 1; k < sites.size(); ++k) {
      const double depth = system->ContactAt(y, static_cast<int>(k)).penetration / sites[k].contact.clearance;
      if (!(depth > 1)) continue;
      f.Refuse({s.file, s.SettingMark("analyses.transient.initial.eccentricity"), "analyses.transient.initial.eccentricity",
                fmt::format("the start sets contact 1 at {:g} of its clearance, which puts contact {} {:.3g} of its "
                            "clearances into its stator (the starting mode moves it that far): give contact {} a larger "
                            "clearance (model.contacts[{}].clearance) or start with a smaller initial.eccentricity{}",
                            t.initial_eccentricity, k + 1, depth, k + 1, k, plan.CaseContext(c.index(), c.case_values()))},
               fmt::format("transient start {}", k));
    }
  }
};

}  // namespace

std::unique_ptr<Contribution> OneContactAnalyses() { return std::make_unique<SeveralContacts>(); }

}  // namespace studyrun::run::preflight
