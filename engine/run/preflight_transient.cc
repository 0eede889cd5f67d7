// The transient analysis's part of the pre-flight: what its runs cannot do,
// refused before any is started, and how long they will be. (The counts its
// state holds, rotor modes and stator coordinates, are rules of the model the
// plan checks: they need no physics.)
// - Every run must be able to settle: its window, duration_s x (1 -
//   settle_fraction), holds at least kMinWindowPeriods periods of the slowest
//   precession it can show.
// - A run expected to need far more integrator steps than usual is warned of.
#include <fmt/format.h>

#include "engine/run/preflight_contribution.h"
#include "engine/transient/rub_system.h"
#include "engine/transient/simulate.h"

namespace studyrun::run::preflight {

namespace {

// The usual runs take 1e4-1e5 steps, and 5e7 took a minute before failing.
constexpr double kManyStepsWarning = 2e6;

class Limits final : public Contribution {
 public:
  size_t Cases(const study::Plan& plan) const override { return plan.study().transient ? plan.size() : 0; }

  void Look(const study::Plan& plan, const CaseView& c, Findings& f) override {
    const study::Study& s = plan.study();
    const transient::TransientConfig& t = *s.transient;
    const transient::RubModel m = transient::MakeRubModel(c.built(), c.rotor());
    const auto speeds = t.speed_profile ? std::vector<double>{t.speed_profile->from_rpm} : t.speeds_rpm;
    for (double rpm : speeds) {
      const transient::RunEstimate e = transient::EstimateRun(m, t, rpm);
      if (e.expected_steps > most_steps_) {
        most_steps_ = e.expected_steps;
        most_steps_fastest_hz_ = e.fastest_hz;
        most_steps_text_ = fmt::format("{:g} rpm{}", rpm, plan.CaseContext(c.index(), c.case_values()));
      }
      if (e.window_periods() >= transient::kMinWindowPeriods) continue;
      const std::string key = e.rolling_limits && !t.speed_profile ? "analyses.transient.speeds_rpm"
                                                                    : "analyses.transient.duration_s";
      const std::string message = fmt::format(
          "at {:g} rpm the slowest expected precession is {:.3g} Hz ({}); the settled window, duration_s x (1 - "
          "settle_fraction) = {:.3g} s, holds {:.3g} of its periods, fewer than {:g}: raise {}{}",
          rpm, e.precession_hz, e.rolling_limits ? "rolling, omega r / C_r" : "the lowest natural frequency",
          e.window_s, e.window_periods(), transient::kMinWindowPeriods,
          e.rolling_limits ? "the speed or duration_s" : "duration_s", plan.CaseContext(c.index(), c.case_values()));
      f.Refuse({s.file, s.SettingMark(key), key, message}, key + "window");
    }
  }

  void Finish(const study::Plan& plan, Findings& f) override {
    if (most_steps_ > kManyStepsWarning)
      f.Warn("steps", fmt::format("analyses.transient: the longest run ({}) needs at least {:.2g} integrator steps "
                                  "(fastest motion {:.3g} Hz over {:g} s), far above the usual 1e4-1e5: each such run "
                                  "may take minutes",
                                  most_steps_text_, most_steps_, most_steps_fastest_hz_,
                                  plan.study().transient->duration_s));
  }

 private:
  double most_steps_ = 0, most_steps_fastest_hz_ = 0;
  std::string most_steps_text_;
};

}  // namespace

std::unique_ptr<Contribution> TransientLimits() { return std::make_unique<Limits>(); }

}  // namespace studyrun::run::preflight
