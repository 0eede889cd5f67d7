// The supports' part of the pre-flight: a finite-element rotor on anisotropic
// or cross-coupled bearings or seals, or on pedestals, is described by the
// two-plane model (engine/model/two_plane.h), which the modal analysis, the
// unbalance response and the static deflection read. The rub analyses
// (analytic, transient) read the modal rotor with the supports'
// forward-backward coupling (modal_rotor.h) for constant coefficients; a
// table against speed is not projected (the rotor would hold its first row at
// every speed), nor is a pedestal: rather than answer for another machine,
// such a study is refused at the support's key. The analytic analysis on
// anisotropic supports needs every kept mode damped
// (analytic/directional_receptance.h).
// A support tabulated against speed must cover the modal analysis's and the
// unbalance response's speeds
// (or hold its end rows: extrapolate: hold).
#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/model/bearing_coefficients.h"
#include "engine/run/preflight_contribution.h"

namespace studyrun::run::preflight {

namespace {

// The rub analyses a study asks for: "analyses.analytic, analyses.transient",
// one of them, or "".
std::string RubAnalyses(const study::Study& s) {
  std::string out;
  for (const auto& [on, name] : {std::pair{s.analytic.has_value(), "analytic"}, std::pair{s.transient.has_value(), "transient"}})
    if (on) out += (out.empty() ? "analyses." : ", analyses.") + std::string(name);
  return out;
}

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
    RefusePedestals(plan, fe, bearings, f);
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
        if (s.unbalance)
          for (double rpm : s.unbalance->speeds_rpm)
            if (auto rule = model::CheckTableCovers(b, rpm); !rule.empty()) {
              f.Refuse({s.file, plan.MarkOf(parameter), key,
                        fmt::format("entry {}: {} (analyses.unbalance.speeds_rpm)", i + 1, rule)},
                       key + "table-unbalance");
              break;
            }
        if (s.statics && b.table) {
          f.Refuse({s.file, plan.MarkOf(parameter), key,
                    fmt::format("entry {} is tabulated against running speed: analyses.static needs its coefficients at "
                                "rest, which the table does not give (give constant coefficients in a study of the "
                                "static deflection)",
                                i + 1)},
                   key + "static");
          return;
        }
        if (model::IsIsotropic(b) || !b.table) continue;
        // The rub analyses hold constant anisotropic coefficients, not a table.
        const std::string readers = RubAnalyses(s);
        if (readers.empty()) continue;
        const bool one = readers.find(',') == std::string::npos;
        f.Refuse({s.file, plan.MarkOf(parameter), key,
                  fmt::format("entry {} is tabulated against speed: analyses.modal and analyses.unbalance read it at "
                              "each speed; {} read{} no table (they take constant coefficients, anisotropic or "
                              "cross-coupled ones too)",
                              i + 1, readers, one ? "s" : "")},
                 key);
        return;
      }
    // Black's analysis on anisotropic supports solves the directional
    // receptance, which has real poles at an undamped mode.
    if (s.analytic && !model::HasIsotropicCoefficients(fe)) {
      static const size_t zeta = model::ParameterIndex("rotor.damping_ratio");
      const model::ModalRotor* reduced = nullptr;
      try {
        reduced = &c.rotor();
      } catch (const std::invalid_argument&) {
        return;  // the case fails when run, with this reason (plan says so)
      }
      const model::ModalRotor& rotor = *reduced;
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
  }

  // A bearing on a pedestal: its two degrees of freedom are the two-plane
  // model's, which the rub analyses and the static deflection do not read.
  static void RefusePedestals(const study::Plan& plan, const model::FiniteElementRotor& fe, size_t parameter, Findings& f) {
    const study::Study& s = plan.study();
    for (size_t i = 0; i < fe.bearings.size(); ++i) {
      if (!fe.bearings[i].HasPedestal()) continue;
      const std::string readers = RubAnalyses(s);
      if (readers.empty()) return;
      const std::string key = "model." + model::ModelParameters()[parameter].path;
      f.Refuse({s.file, plan.MarkOf(parameter), key,
                fmt::format("entry {} sits on a pedestal: analyses.modal, analyses.unbalance and analyses.static hold "
                            "it (the two-plane model); {} do{} not yet",
                            i + 1, readers, readers.find(',') == std::string::npos ? "es" : "")},
               key + "pedestal");
      return;
    }
  }
};

}  // namespace

std::unique_ptr<Contribution> AnisotropicSupports() { return std::make_unique<Supports>(); }

}  // namespace studyrun::run::preflight
