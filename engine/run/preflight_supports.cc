// The supports' part of the pre-flight: a finite-element rotor on anisotropic
// or cross-coupled bearings or seals is described by the two-plane model
// (engine/model/two_plane.h), which the modal analysis reads. The rub
// analyses (analytic, transient) read the one-plane modal rotor, which holds
// only each support's mean direct terms: rather than answer for another
// machine, such a study with a rub analysis is refused at the support's key.
// A support tabulated against speed must cover the modal analysis's speeds
// (or hold its end rows: extrapolate: hold).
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
    return s.analytic || s.transient || s.modal || s.unbalance || s.statics ? std::min<size_t>(plan.size(), 2000) : 0;
  }

  void Look(const study::Plan& plan, const CaseView& c, Findings& f) override {
    static const size_t bearings = model::ParameterIndex("rotor.bearings"), seals = model::ParameterIndex("rotor.seals");
    const auto* built = c.built().rotor.As<model::FiniteElementRotor>();
    if (!built) return;
    const model::FiniteElementRotor& fe = *built;
    const study::Study& s = plan.study();
    for (const auto& [list, parameter] : {std::pair{&fe.bearings, bearings}, std::pair{&fe.seals, seals}})
      for (size_t i = 0; i < list->size(); ++i) {
        const model::Bearing& b = (*list)[i];
        const std::string key = "model." + model::ModelParameters()[parameter].path;
        if (s.modal)
          for (double rpm : s.modal->speeds_rpm)
            if (auto rule = model::CheckTableCovers(b, rpm); !rule.empty()) {
              f.Refuse({s.file, plan.MarkOf(parameter), key,
                        fmt::format("entry {}: {} (analyses.modal.speeds_rpm)", i + 1, rule)},
                       key + "table");
              break;
            }
        if (model::IsIsotropic(b)) continue;
        // The analyses that read the one-plane model (each support's mean
        // direct terms): they would answer for another machine.
        std::string one_plane;
        for (const auto& [on, name] : {std::pair{s.analytic.has_value(), "analytic"}, std::pair{s.transient.has_value(), "transient"},
                                       std::pair{s.unbalance.has_value(), "unbalance"}, std::pair{s.statics.has_value(), "static"}})
          if (on) one_plane += (one_plane.empty() ? "analyses." : ", analyses.") + std::string(name);
        if (one_plane.empty()) continue;
        f.Refuse({s.file, plan.MarkOf(parameter), key,
                  fmt::format("entry {} is {} (kxx != kyy, cxx != cyy, a cross term or a table against speed): "
                              "only analyses.modal reads the two-plane model that holds it; {} read{} the one-plane "
                              "model and need{} constant isotropic supports",
                              i + 1, b.table ? "tabulated against speed" : "anisotropic or cross-coupled", one_plane,
                              one_plane.find(',') == std::string::npos ? "s" : "", one_plane.find(',') == std::string::npos ? "s" : "")},
                 key);
        return;
      }
    // The two-plane model's modal analysis gives modes and their whirl, not
    // yet their shapes: say so rather than leave mode_shapes empty.
    if (s.modal && s.modal->shapes && !model::HasIsotropicSupports(fe))
      f.Refuse({s.file, s.SettingMark("analyses.modal.shapes"), "analyses.modal.shapes",
                "the mode shapes of a rotor on anisotropic, cross-coupled or tabulated supports (the two-plane model) "
                "are not computed yet: leave shapes out (its modes, damping and whirl are)"},
               "shapes");
  }
};

}  // namespace

std::unique_ptr<Contribution> AnisotropicSupports() { return std::make_unique<Supports>(); }

}  // namespace studyrun::run::preflight
