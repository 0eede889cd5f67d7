// The supports' part of the pre-flight: a finite-element rotor on anisotropic
// or cross-coupled bearings or seals is described by the two-plane model
// (engine/model/two_plane.h), which the modal analysis reads. The rub
// analyses (analytic, transient) read the modal rotor with the supports'
// forward-backward coupling (modal_rotor.h, issue 22) for constant
// coefficients; a table against speed is not projected (the rotor would hold
// its first row at every speed), and the unbalance and static analyses read
// the one-plane model's mean terms only: rather than answer for another
// machine, such a study is refused at the support's key. The analytic
// analysis on anisotropic supports needs every kept mode damped
// (analytic/directional_receptance.h).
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
        // direct terms): they would answer for another machine. The rub
        // analyses hold constant anisotropic coefficients, not a table.
        std::string one_plane;
        const bool table = b.table.has_value();
        for (const auto& [on, name] : {std::pair{table && s.analytic.has_value(), "analytic"},
                                       std::pair{table && s.transient.has_value(), "transient"},
                                       std::pair{s.unbalance.has_value(), "unbalance"}, std::pair{s.statics.has_value(), "static"}})
          if (on) one_plane += (one_plane.empty() ? "analyses." : ", analyses.") + std::string(name);
        if (one_plane.empty()) continue;
        const bool one = one_plane.find(',') == std::string::npos;
        f.Refuse({s.file, plan.MarkOf(parameter), key,
                  table ? fmt::format("entry {} is tabulated against speed: analyses.modal reads it at each speed; {} "
                                      "read{} no table (analytic and transient take constant coefficients, anisotropic "
                                      "or cross-coupled ones too; unbalance and static constant isotropic ones)",
                                      i + 1, one_plane, one ? "s" : "")
                        : fmt::format("entry {} is anisotropic or cross-coupled (kxx != kyy, cxx != cyy or a cross "
                                      "term): analyses.modal, analytic and transient read it; {} read{} the one-plane "
                                      "model and need{} isotropic supports",
                                      i + 1, one_plane, one ? "s" : "", one ? "s" : "")},
                 key);
        return;
      }
    // Black's analysis on anisotropic supports solves the directional
    // receptance, which has real poles at an undamped mode.
    if (s.analytic && !model::HasIsotropicSupports(fe)) {
      static const size_t zeta = model::ParameterIndex("rotor.damping_ratio");
      const model::ModalRotor& rotor = c.rotor();
      for (size_t i = 0; i < rotor.modes.size(); ++i)
        if (!(rotor.Damping(i, i) > 0)) {
          const std::string key = "model." + model::ModelParameters()[zeta].path;
          f.Refuse({s.file, plan.MarkOf(zeta), key,
                    fmt::format("mode {} has no damping (damping ratio 0 and no bearing damping that moves it): "
                                "analyses.analytic on anisotropic or cross-coupled supports needs every kept mode "
                                "damped; give a damping ratio > 0",
                                i + 1)},
                   key + "anisotropic");
          break;
        }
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
