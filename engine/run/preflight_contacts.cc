// The several contacts' part of the pre-flight (contract section "Several
// contacts"): an analysis that reads one contact only must not answer for a
// model with several. Each analysis that handles every contact drops its
// name from kOneContactAnalyses.
#include <fmt/format.h>

#include "engine/run/preflight_contribution.h"

namespace studyrun::run::preflight {

namespace {

class SeveralContacts final : public Contribution {
 public:
  size_t Cases(const study::Plan& plan) const override {
    const study::Study& s = plan.study();
    return s.transient ? std::min<size_t>(plan.size(), 2000) : 0;  // analytic reads every contact (contact_families.h)
  }

  void Look(const study::Plan& plan, const CaseView& c, Findings& f) override {
    static const size_t more = model::ParameterIndex("more_contacts");
    if (c.built().more_contacts.empty()) return;
    const study::Study& s = plan.study();
    std::string one_contact;
    for (const auto& [on, name] : {std::pair{s.transient.has_value(), "transient"}})
      if (on) one_contact += (one_contact.empty() ? "analyses." : ", analyses.") + std::string(name);
    if (one_contact.empty()) return;
    f.Refuse({s.file, plan.MarkOf(more), "model.contacts",
              fmt::format("lists {} contacts: {} read{} one contact only in this build", c.built().more_contacts.size() + 1,
                          one_contact, one_contact.find(',') == std::string::npos ? "s" : "")},
             "contacts");
  }
};

}  // namespace

std::unique_ptr<Contribution> OneContactAnalyses() { return std::make_unique<SeveralContacts>(); }

}  // namespace studyrun::run::preflight
