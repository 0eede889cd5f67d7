#include "engine/analytic/whip_diagnosis.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "engine/analytic/analysis.h"
#include "engine/analytic/stator_receptance.h"
#include "engine/common/units.h"
#include "engine/model/stator_description.h"

namespace studyrun::analytic {

const char* Name(WhipSearch w) {
  switch (w) {
    case WhipSearch::kFound: return "found";
    case WhipSearch::kBeyondSweep: return "beyond_sweep";
    case WhipSearch::kNone: return "none";
  }
  return "none";
}

double WhipProbeFrequencyHz(const model::ModalRotor& rotor, const model::Stator& stator, const NormalCompliance& normal) {
  double highest = DerivedMaxFrequencyHz(rotor, stator);  // already 1.25 x
  const double c = normal.LinearSprings() + normal.FoldSlope();
  if (c > 0)
    for (const auto& mode : rotor.modes) {
      const double phi2 = mode.shape_at_contact * mode.shape_at_contact;
      if (phi2 <= 0) continue;
      // k_i = omega_i^2 / phi2, m_i = 1 / phi2: (k_i + 1/c) / m_i = omega_i^2 + phi2 / c.
      highest = std::max(highest, 1.25 * std::sqrt(mode.natural_frequency * mode.natural_frequency + phi2 / c) / kTwoPi);
    }
  return highest;
}

namespace {

// x rounded up to 3 significant digits: a sweep end a user would type.
double RoundUp3(double x) {
  const double scale = std::pow(10.0, std::floor(std::log10(x)) - 2);
  return std::ceil(x / scale * (1 - 1e-12)) * scale;
}

}  // namespace

WhipSearchVerdict JudgeWhipSearch(const Receptance& s, double mu, double max_frequency_hz, const NormalCompliance& normal,
                                  const WhirlAnalysis& w, double probe_hz) {
  WhipSearchVerdict v;
  if (w.whip_hz) return v;
  v.search = WhipSearch::kNone;
  // The jump is inside the sweep: every band under it is inside too (none is
  // clipped), so the whip is decided: mu lies at or below their threshold.
  if (w.sign_change_hz) {
    v.reason = "below_threshold";
    return v;
  }
  if (!(probe_hz > max_frequency_hz)) {  // nothing above the sweep can pin the contact
    v.reason = "no_jump";
    return v;
  }
  const WhirlAnalysis wide = AnalyzeWhirl(s, mu, probe_hz, normal);
  if (wide.whip_hz && wide.sign_change_hz) {
    v.search = WhipSearch::kBeyondSweep;
    v.reason = "jump_above_sweep";
    v.suggested_max_frequency_hz = RoundUp3(1.25 * *wide.sign_change_hz);
  } else {
    v.reason = wide.sign_change_hz ? "below_threshold" : "no_jump";
  }
  return v;
}

namespace {

double MassOf(const model::JeffcottRotor& j) { return j.mass; }
double MassOf(const model::UniformBeamRotor& b) { return b.density * model::SectionArea(b) * b.length; }
double MassOf(const model::FiniteElementRotor& fe) {
  double mass = 0;
  for (const auto& s : fe.sections)
    mass += fe.density * kPi / 4 * (s.diameter * s.diameter - s.inner_diameter * s.inner_diameter) * s.length;
  for (const auto& d : fe.disks) mass += d.mass;
  return mass;
}

}  // namespace

double RotorMass(const model::Rotor& r) {
  return std::visit([](const auto& kind) { return MassOf(kind); }, r.kind);
}

std::optional<WhipMode> IdentifyWhipMode(const model::Model& m, const model::ModalRotor& rotor, const WhirlAnalysis& w) {
  if (!w.whip_hz || !w.sign_change_hz || rotor.modes.empty()) return std::nullopt;
  const double wp2 = std::pow(kTwoPi * *w.sign_change_hz, 2);
  double total = 0, best_q2 = -1;
  size_t best = 0;
  for (size_t i = 0; i < rotor.modes.size(); ++i) {
    const auto& mode = rotor.modes[i];
    const double gap = mode.natural_frequency * mode.natural_frequency - wp2;
    const double q = gap != 0 ? mode.shape_at_contact / gap : HUGE_VAL;
    const double q2 = std::isfinite(q) ? q * q : HUGE_VAL;
    total += q2;
    if (q2 > best_q2) {
      best_q2 = q2;
      best = i;
    }
  }
  const auto& mode = rotor.modes[best];
  const double phi2 = mode.shape_at_contact * mode.shape_at_contact;
  if (!(phi2 > 0)) return std::nullopt;
  WhipMode out;
  out.k = static_cast<int>(best) + 1;
  out.mode_hz = mode.natural_frequency / kTwoPi;
  out.share = std::isfinite(total) && total > 0 ? best_q2 / total : 1.0;
  // Its own pinned frequency with the stator's static stiffness (a series
  // spring's own) and a lumped stator's mass, as DerivedMaxFrequencyHz.
  const StatorReceptance beta(m.stator);
  const model::StatorDescription& d = beta.description();
  const double ks = d.form == model::StatorDescription::Form::kSeriesSpring ? d.stiffness : beta.static_stiffness();
  const double ms = d.lumped ? d.mass : 0.0;
  const double kk = mode.natural_frequency * mode.natural_frequency / phi2, mk = 1 / phi2;
  out.pinned_hz = std::isfinite(ks) ? std::sqrt((kk + ks) / (mk + ms)) / kTwoPi : out.mode_hz;
  std::vector<std::string> why;
  for (const auto& r : beta.resonances())
    if (std::abs(r.frequency - mode.natural_frequency) <= kCoincidenceBand * mode.natural_frequency) {
      why.push_back("stator_near_mode");
      break;
    }
  const double mass = RotorMass(m.rotor);
  if (mass > 0 && std::abs(mode.shape_at_contact) * std::sqrt(mass) < kNodeAmplitude) why.push_back("contact_near_node");
  for (size_t i = 0; i < why.size(); ++i) out.coincidence += (i ? "," : "") + why[i];
  return out;
}

}  // namespace studyrun::analytic
