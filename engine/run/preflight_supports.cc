// The supports' part of the pre-flight: a finite-element rotor on anisotropic
// or cross-coupled bearings or seals is described by the two-plane model
// (engine/model/two_plane.h), which the modal analysis reads. The rub
// analyses (analytic, transient) read the one-plane modal rotor, which holds
// only each support's mean direct terms: rather than answer for another
// machine, such a study with a rub analysis is refused at the support's key.
#include <algorithm>

#include <fmt/format.h>

#include "engine/model/bearing_coefficients.h"
#include "engine/run/preflight_contribution.h"

namespace studyrun::run::preflight {

namespace {

class Supports final : public Contribution {
 public:
  size_t Cases(const study::Plan& plan) const override {
    const study::Study& s = plan.study();
    return s.analytic || s.transient ? std::min<size_t>(plan.size(), 2000) : 0;
  }

  void Look(const study::Plan& plan, const CaseView& c, Findings& f) override {
    static const size_t type = model::ParameterIndex("rotor.type"), bearings = model::ParameterIndex("rotor.bearings"),
                        seals = model::ParameterIndex("rotor.seals");
    const auto* word = std::get_if<std::string>(&c.values()[type]);
    if (!word || *word != model::ToString(model::RotorType::kFiniteElement)) return;
    const model::FiniteElementRotor& fe = c.built().rotor.fe;
    for (const auto& [list, parameter] : {std::pair{&fe.bearings, bearings}, std::pair{&fe.seals, seals}})
      for (size_t i = 0; i < list->size(); ++i) {
        if (model::IsIsotropic((*list)[i])) continue;
        const std::string key = "model." + model::ModelParameters()[parameter].path;
        f.Refuse({plan.study().file, plan.MarkOf(parameter), key,
                  fmt::format("entry {} is anisotropic or cross-coupled (kxx != kyy, cxx != cyy or a cross term): "
                              "only analyses.modal reads the two-plane model that holds it; analyses.analytic and "
                              "analyses.transient read the one-plane model and need isotropic supports",
                              i + 1)},
                 key);
        return;
      }
  }
};

}  // namespace

std::unique_ptr<Contribution> AnisotropicSupports() { return std::make_unique<Supports>(); }

}  // namespace studyrun::run::preflight
