// The analytic analysis's part of the pre-flight: whether its sweep,
// (0, max_frequency_hz], covers the rolling precession of the fastest
// transient speed, omega r / C_r. Above the whip onset whip is the prediction
// whatever the rolling rate, so only a sweep that finds no whip leaves such a
// speed uncovered. Looked at once, on the first case (of the first 2000) that
// the speed outruns: an FE case's analysis costs milliseconds.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/analytic/analysis.h"
#include "engine/run/preflight_contribution.h"

namespace studyrun::run::preflight {

namespace {

class Coverage final : public Contribution {
 public:
  size_t Cases(const study::Plan& plan) const override {
    const study::Study& s = plan.study();
    const bool applies = s.analytic && s.analytic->max_frequency_hz > 0 && s.transient;
    return applies ? std::min<size_t>(plan.size(), 2000) : 0;
  }

  void Look(const study::Plan& plan, const CaseView& c, Findings& f) override {
    if (checked_) return;
    static const size_t clearance = model::ParameterIndex("contact.clearance"),
                        radius = model::ParameterIndex("rotor.radius");
    const auto* cr = std::get_if<double>(&c.values()[clearance]);
    const auto* r = std::get_if<double>(&c.values()[radius]);
    if (!cr || !r || !(*r > 0) || !(*cr > 0)) return;
    const study::Study& s = plan.study();
    const auto& t = *s.transient;
    const double fastest = t.speed_profile ? std::max(t.speed_profile->from_rpm, t.speed_profile->to_rpm)
                                           : *std::max_element(t.speeds_rpm.begin(), t.speeds_rpm.end());
    const double rolling_hz = fastest / 60 * *r / *cr;  // omega r / C_r
    if (!(rolling_hz > s.analytic->max_frequency_hz)) return;
    checked_ = true;
    if (!WhipFound(*s.analytic, c))
      f.Warn("rolling", fmt::format("at {:g} rpm rolling precesses at {:.3g} Hz (omega r / C_r), beyond "
                                    "analyses.analytic.max_frequency_hz = {:g} Hz: the analytic prediction cannot "
                                    "cover that speed",
                                    fastest, rolling_hz, s.analytic->max_frequency_hz));
  }

 private:
  static bool WhipFound(const analytic::AnalyticConfig& config, const CaseView& c) {
    try {
      return analytic::EvaluateAnalytic(config, c.built()).whirl.whip_hz.has_value();
    } catch (const std::exception&) {
      return false;  // a case that fails fails in its run, with its reason
    }
  }
  bool checked_ = false;
};

}  // namespace

std::unique_ptr<Contribution> AnalyticCoverage() { return std::make_unique<Coverage>(); }

}  // namespace studyrun::run::preflight
