#include "engine/study/analysis_settings.h"

#include <fmt/format.h>

#include "engine/model/parameter_value.h"
#include "engine/study/study.h"

namespace studyrun::study {

namespace {

using A = analytic::AnalyticConfig;
using T = transient::TransientConfig;
using M = analytic::ModalConfig;
using U = analytic::UnbalanceConfig;
using S = analytic::StaticConfig;

bool Positive(double x) { return x > 0; }
bool Fraction(double x) { return x >= 0 && x < 1; }
bool Tolerance(double x) { return x >= 1e-14 && x <= 1e-2; }

std::string Numbers(const std::vector<double>& xs) { return model::CanonicalText(model::ParameterValue(xs)); }

// One canonical line per setting: numbers round-trip exactly; an absent
// speed profile writes no line (so hashes of studies without one are as before).
void AppendLine(std::string& out, const std::string& key, double v) { out += fmt::format("{}={:.17g}\n", key, v); }
void AppendLine(std::string& out, const std::string& key, int v) { out += fmt::format("{}={}\n", key, v); }
void AppendLine(std::string& out, const std::string& key, const std::vector<double>& v) {
  out += fmt::format("{}={}\n", key, Numbers(v));
}
// A switch is written only when it is on (the start: `analytic`), not at its
// default: the hashes of studies that do not ask for it stay as they were.
void AppendLine(std::string& out, const std::string& key, bool on, SettingKind kind) {
  if (on) out += key + (kind == SettingKind::kStartFrom ? "=analytic\n" : "=true\n");
}
void AppendLine(std::string& out, const std::string& key, const std::optional<double>& v) {
  if (v) AppendLine(out, key, *v);  // absent: no line (hashes of studies without it unchanged)
}
// A record list: each record's fields in order, an absent location as '-'.
std::string Location(const std::optional<double>& z) { return z ? fmt::format("{:.17g}", *z) : "-"; }
void AppendLine(std::string& out, const std::string& key, const std::vector<analytic::UnbalanceMass>& v) {
  out += key + "=";
  for (const auto& u : v) out += fmt::format("[{},{:.17g},{:.17g}]", Location(u.location), u.magnitude, u.phase_deg);
  out += "\n";
}
void AppendLine(std::string& out, const std::string& key, const std::vector<analytic::UnbalanceProbe>& v) {
  out += key + "=";
  for (const auto& p : v) out += fmt::format("[{},{:.17g}]", Location(p.location), p.angle_deg);
  out += "\n";
}
void AppendLine(std::string& out, const std::string& key, const std::optional<transient::SpeedProfile>& v) {
  if (v) out += fmt::format("{}={:.17g},{:.17g}\n", key, v->from_rpm, v->to_rpm);
}

}  // namespace

std::string_view AnalysisSetting::section() const {
  const std::string_view rest = path.substr(std::string_view("analyses.").size());
  return rest.substr(0, rest.find('.'));
}

std::string_view AnalysisSetting::key() const { return path.substr(std::string_view("analyses.").size() + section().size() + 1); }

const std::vector<AnalysisSetting>& AnalysisSettings() {
  using K = SettingKind;
  // The order is that of the canonical text: changing it changes every hash.
  static const std::vector<AnalysisSetting> settings = {
      {"analyses.analytic.max_frequency_hz", K::kNumber, Positive, "> 0", 0, "Hz", "derived",
       "upper end of the backward-precession sweep; derived per case when not given: 1.25 × the highest retained mode, "
       "stator frequency and pinned rotor-stator frequency (stored in `analytic.max_frequency_hz`)",
       "80", &A::max_frequency_hz},
      {"analyses.analytic.curve_points", K::kCount, nullptr, "", 1e6, "-", "0",
       "μ\\*(Ω), Re S, Im S stored at this many evenly spaced frequencies (`friction_curve` view)", "10",
       &A::curve_points},
      {"analyses.analytic.speeds_rpm", K::kSpeeds, nullptr, "", 0, "rpm", "none",
       "running speeds for Black's synchronous rub solution (`synchronous_rub` view; needs `rotor.imbalance`)",
       "[1000, 2000]", &A::synchronous_speeds_rpm},
      {"analyses.analytic.contact_compliance", K::kBoolean, nullptr, "", 0, "-", "false",
       "`true`: the contact spring (linear k_L; Hunt-Crossley exactly, at the rolling normal force) acts in series with "
       "the stator along the normal, so bands end where the rolling amplitude diverges, and band speeds are "
       "Ω (C_r + δ) / r with δ from the rolling solution",
       "true", &A::contact_compliance},
      {"analyses.transient.speeds_rpm", K::kSpeeds, nullptr, "", 0, "rpm", "required*",
       "running speeds, one run each (*or `speed_profile`)", "[150, 300]", &T::speeds_rpm},
      {"analyses.transient.duration_s", K::kNumber, Positive, "> 0", 0, "s", "10", "simulated time per run", "3",
       &T::duration_s},
      {"analyses.transient.settle_fraction", K::kNumber, Fraction, "in [0, 1)", 0, "-", "0.6",
       "leading fraction of the run discarded before the averages", "0.5", &T::settle_fraction},
      {"analyses.transient.initial.eccentricity", K::kNumber, Positive, "> 0", 0, "-", "1.0005",
       "\\|Z_r(b)\\|/C_r at t = 0, through the first mode that moves the contact", "1.002", &T::initial_eccentricity},
      {"analyses.transient.initial.precession_hz", K::kNumber, nullptr, "", 0, "Hz", "0",
       "initial precession of that displacement (negative = backward)", "-3", &T::initial_precession_hz},
      {"analyses.transient.initial.from", K::kStartFrom, nullptr, "", 0, "-", "default",
       "`analytic`: start on the analytic rolling-whirl orbit inside the first band (precession ω r / C_r, or with "
       "`analytic.contact_compliance` ω r / (C_r + δ(N)) on the compliant orbit), on the whip orbit above the onset "
       "(else as `default`: eccentricity and precession_hz above)",
       "analytic", &T::initial_from_analytic},
      {"analyses.transient.initial.impact_velocity", K::kNumber, Positive, "> 0", 0, "m/s", "none",
       "a radial impact: at t = 0 the contact point moves outward into the stator at this speed, on top of the default "
       "start (a rub that really begins, where a start at rest bounces off and never touches again; with "
       "`from: analytic` only the runs that start as `default` get it)",
       "0.5", &T::initial_impact_velocity},
      {"analyses.transient.relative_tolerance", K::kNumber, Tolerance, "in [1e-14, 1e-2]", 0, "-", "1e-6",
       "integrator error per step (converged: halving it moves precession by < 1e-6)", "1e-7", &T::relative_tolerance},
      {"analyses.transient.absolute_tolerance", K::kNumber, Positive, "> 0", 0, "m, m/s", "1e-10",
       "integrator absolute error at the contact", "1e-11", &T::absolute_tolerance},
      {"analyses.transient.store_series", K::kCount, nullptr, "", kMaxSeriesPoints, "-", "0",
       "evenly spaced time-history points per run, at most 100,000 (`series` view: rotor and stator x/y, N, V_t, speed)",
       "50", &T::store_series},
      {"analyses.transient.series_rate_hz", K::kNumber, Positive, "> 0", 0, "Hz", "none",
       "the stored series as a sample rate instead of store_series: rate x duration_s points (at most 100,000); "
       "20 points per period of the fastest orbit keeps it smooth",
       "1500", &T::series_rate_hz},
      {"analyses.transient.track_windows", K::kCount, nullptr, "", 1e5, "-", "auto",
       "windows of the time-resolved precession (`precession_track`); auto = 100 when the speed varies", "20",
       &T::track_windows},
      {"analyses.transient.speed_profile", K::kSpeedProfile, nullptr, "", 0, "rpm", "none",
       "`{from_rpm, to_rpm}`: a linear run-up or run-down over the run", "{from_rpm: 300, to_rpm: 100}",
       &T::speed_profile},
      {"analyses.modal.speeds_rpm", K::kSpeedsFromRest, nullptr, "", 0, "rpm", "required",
       "running speeds (>= 0) of the whirl modes (`modes` view, Campbell diagram)", "[0, 1500, 3000]", &M::speeds_rpm},
      {"analyses.modal.modes", K::kCount, nullptr, "", 1000, "-", "16",
       "frequencies kept per whirl direction at each speed, from the full model", "8", &M::modes},
      {"analyses.modal.shapes", K::kBoolean, nullptr, "", 0, "-", "false",
       "`true`: store every mode's shape at every station and speed (`mode_shapes` view; many rows)", "true",
       &M::shapes},
      {"analyses.unbalance.speeds_rpm", K::kSpeeds, nullptr, "", 0, "rpm", "required",
       "running speeds of the steady unbalance response (`unbalance_response`, `bearing_loads` views)", "[1000, 2000]",
       &U::speeds_rpm},
      {"analyses.unbalance.unbalances", K::kUnbalances, nullptr, "", 0, "m, kg m, deg", "required",
       "`[{location, magnitude, phase_deg}]`: unbalances m e at a location on the rotor (none on a Jeffcott rotor; "
       "left out: the rotor's `imbalance_location`), at an angle on the shaft from x at t = 0 (phase_deg defaults to 0)",
       "[{location: 0.3, magnitude: 1.0e-4, phase_deg: 90}]", &U::unbalances},
      {"analyses.unbalance.probes", K::kProbes, nullptr, "", 0, "m, deg", "required",
       "`[{location, angle_deg}]`: where the response is read (none on a Jeffcott rotor; left out: the "
       "contact location) and along which direction, from x towards y (angle_deg defaults to 0)",
       "[{location: 0.3, angle_deg: 90}]", &U::probes},
      {"analyses.static.gravity", K::kBoolean, nullptr, "", 0, "-", "false",
       "`true`: the static deflection and bearing loads under the rotor's weight, gravity along -y "
       "(`static_deflection`, `static_bearing_loads` views)",
       "true", &S::gravity},
  };
  return settings;
}

std::string AnalysesCanonicalText(const Study& s) {
  std::string out;
  for (const auto& setting : AnalysisSettings()) {
    const std::string_view section = setting.section();
    const bool present = section == "analytic"    ? s.analytic.has_value()
                         : section == "transient" ? s.transient.has_value()
                         : section == "unbalance" ? s.unbalance.has_value()
                         : section == "static"    ? s.statics.has_value()
                                                  : s.modal.has_value();
    if (!present) continue;
    const std::string key = std::string(section) + "." + std::string(setting.key());
    std::visit(
        [&](auto member) {
          const auto& value = ConfigOf(s, member).*member;
          if constexpr (std::is_same_v<std::decay_t<decltype(value)>, bool>)
            AppendLine(out, key, value, setting.kind);
          else
            AppendLine(out, key, value);
        },
        setting.member);
  }
  return out;
}

}  // namespace studyrun::study
