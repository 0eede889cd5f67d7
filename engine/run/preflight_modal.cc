// The modal analysis's part of the pre-flight: what it will cost. It solves
// the rotor's full model at every speed (every mode of a finite-element mesh,
// not the modes the rub analyses keep), so a fine mesh swept over many
// speeds takes long before the first result: `plan` and `run` say so.
//
// Measured: issue 24 found about 0.1 s per speed for a 45-element rotor (92
// degrees of freedom per plane); the two-disk rotor's modal study at 45 and
// at 90 elements (49 speeds, 2 cases, --jobs 1, on a loaded 2-core machine)
// took 48.7 s and 175.2 s, a ratio of 3.6 for twice the degrees of freedom:
// the time grows about as their square over this range (the dense
// eigenproblem's cube takes over on larger meshes, so this underestimates
// those: it is a warning, not a promise).
// A uniform beam's closed form and a Jeffcott rotor cost nothing to speak of.
// Those figures are the dense solve's. Since issue 21 a few modes per
// direction come from a shift-invert Arnoldi iteration (4 modes of the
// 45-element rotor at 61 speeds: 0.27 s against 4.5 s), and the dense solve is
// its fallback (16 modes, the default, fall back): the estimate is the most
// the analysis takes, and `modes` is named as the way to a quicker one.
#include <cmath>

#include <fmt/format.h>

#include "engine/model/fe_rotor.h"
#include "engine/run/preflight_contribution.h"

namespace studyrun::run::preflight {

namespace {

constexpr double kSecondsPerSpeed = 0.1;  // at kReferenceDofs
constexpr double kReferenceDofs = 92;
constexpr double kCostExponent = 2;
constexpr double kWarnSeconds = 60;       // said above this, summed over the cases

class Cost final : public Contribution {
 public:
  size_t Cases(const study::Plan& plan) const override { return plan.study().modal ? plan.size() : 0; }

  void Look(const study::Plan& plan, const CaseView& c, Findings&) override {
    const model::Rotor& rotor = c.built().rotor;
    const auto* fe = rotor.As<model::FiniteElementRotor>();
    if (!fe) return;
    const int dofs = 2 * static_cast<int>(model::BuildMesh(*fe).nodes.size());
    const double per_speed = kSecondsPerSpeed * std::pow(dofs / kReferenceDofs, kCostExponent);
    seconds_ += per_speed * static_cast<double>(plan.study().modal->speeds_rpm.size());
    if (dofs > most_dofs_) {
      most_dofs_ = dofs;
      most_per_speed_ = per_speed;
    }
    ++cases_;
  }

  void Finish(const study::Plan& plan, Findings& f) override {
    if (seconds_ <= kWarnSeconds) return;
    f.Warn("modal cost", fmt::format("analyses.modal: solving the full model at {} speeds for {} case{} may take up to "
                                     "{:.0f} s of CPU time ({} degrees of freedom: about {:.2g} s per speed for the dense "
                                     "solve); fewer analyses.modal.modes (4 or so are found iteratively, far faster), "
                                     "fewer speeds_rpm or a coarser mesh give a quicker first look",
                                     plan.study().modal->speeds_rpm.size(), cases_, cases_ == 1 ? "" : "s", seconds_,
                                     most_dofs_, most_per_speed_));
  }

 private:
  double seconds_ = 0, most_per_speed_ = 0;
  int most_dofs_ = 0;
  size_t cases_ = 0;
};

}  // namespace

std::unique_ptr<Contribution> ModalCost() { return std::make_unique<Cost>(); }

}  // namespace studyrun::run::preflight
