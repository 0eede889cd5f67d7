#include "engine/run/evaluate_case.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "engine/analytic/analysis.h"
#include "engine/analytic/contact_families.h"
#include "engine/analytic/modal_analysis.h"
#include "engine/analytic/static_deflection.h"
#include "engine/analytic/unbalance_response.h"
#include "engine/analytic/receptance.h"
#include "engine/analytic/whip_at_speed.h"
#include "engine/common/units.h"
#include "engine/model/modal_rotor.h"
#include "engine/run/regime_words.h"
#include "engine/transient/simulate.h"

namespace studyrun::run {

transient::TransientConfig AnalyticStart(const transient::TransientConfig& given, const analytic::AnalyticCaseResult& a,
                                         const model::Model& m, const model::ModalRotor& rotor, double speed_rpm) {
  transient::TransientConfig c = given;
  // Which steady backward orbit the analytic model puts this speed on:
  // whip above the onset (at the whip frequency), rolling inside the first
  // band, none elsewhere. Rolling is Omega = omega r / C_r on the rigid
  // contact (Eq. 12), or, when the band speeds came from the compliant orbit,
  // Omega = omega r / (C_r + delta(N(Omega))) solved inside the band.
  // A gyroscopic rotor whips spinning at the running speed, not the rolling
  // one: its whip orbit is the one at that speed (whip_at_speed.h), with the
  // receptance whose spin kappa Omega is the running speed there.
  double kappa = m.contact.clearance / m.rotor.radius;
  double omega_hz = 0;
  if (a.onset_rpm && a.whirl.whip_hz && speed_rpm > *a.onset_rpm) {
    omega_hz = *a.whirl.whip_hz;
    if (!rotor.gyroscopic.empty())
      for (const auto& [rpm, hz] : a.whip_at_speed)
        if (rpm == speed_rpm && hz) {
          omega_hz = *hz;
          kappa = RpmToRadS(speed_rpm) / HzToRadS(*hz);
        }
  }
  const analytic::Receptance s(rotor, m.stator, kappa);
  if (omega_hz <= 0 && !a.band_rpm.empty() && speed_rpm >= a.band_rpm.front().first && speed_rpm <= a.band_rpm.front().second) {
    if (!a.contact_compliance) {
      omega_hz = speed_rpm / 60 * m.rotor.radius / m.contact.clearance;
    } else if (const auto hz = analytic::CompliantRollingPrecessionHz(m, s, a.whirl.bands.front(), speed_rpm)) {
      omega_hz = *hz;
    }
  }
  if (omega_hz <= 0) return c;
  // On that orbit e = S F_r with F_r = -N (1 + j mu*) and |e| = C_r + delta(N),
  // delta the normal deflection of the contact spring (and a rotor-only
  // stator's spring): Eq. (12)'s steady state with the contact's compression.
  const analytic::Complex S = s.Backward(kTwoPi * omega_hz);
  const double mu = S.real() != 0 ? -S.imag() / S.real() : 0;
  analytic::AnalyticConfig compliant;
  compliant.contact_compliance = true;
  const auto force = analytic::NormalComplianceOf(compliant, m).RollingForce(S);
  if (!(mu >= 0) || !force) return c;
  const double n = *force;
  c.orbit_start = transient::OrbitStart{-omega_hz, n, mu * n};
  c.initial_precession_hz = -omega_hz;
  return c;
}

transient::TransientConfig CaseTransientConfig(const study::Study& study, const model::CaseValues& values) {
  // A swept start setting: this case's value.
  transient::TransientConfig own = *study.transient;
  for (size_t k = 0; k < study.setting_axes.size(); ++k) {
    const auto& axis = study.setting_axes[k];
    if (axis.flag)
      own.*(axis.flag) = values.settings[k] != 0;  // initial.from: 1 = analytic
    else
      own.*(axis.member) = values.settings[k];
  }
  return own;
}

results::CaseResult EvaluateCase(const study::Study& study, const model::CaseValues& values, bool validated,
                                 const std::atomic<bool>* stop) {
  const auto start = std::chrono::steady_clock::now();
  results::CaseResult r;
  try {
    const model::Model m = validated ? model::BuildValidModel(values.model) : model::BuildModel(values.model);
    model::ModalRotor modes = model::MakeModalRotor(m.rotor);
    for (size_t k = 0; k < modes.modes.size(); ++k) {
      const double w = modes.modes[k].natural_frequency;
      r.rotor_modes.push_back({w / kTwoPi, modes.Damping(k, k) / (2 * w), modes.modes[k].shape_at_contact});
    }
    if (study.modal) {
      r.modal = analytic::EvaluateModal(*study.modal, m, stop);
      if (r.modal->interrupted) return r;  // discarded whole by the runner (CaseResult::Interrupted)
    }
    if (study.unbalance) r.unbalance = analytic::EvaluateUnbalance(*study.unbalance, m);
    if (study.statics) r.statics = analytic::EvaluateStatic(*study.statics, m);
    if (study.analytic) r.analytic = analytic::EvaluateAnalytic(*study.analytic, m, modes);  // contact 1's alone
    if (study.analytic && modes.contacts() > 1)
      r.contact_families = analytic::EvaluateContactFamilies(*study.analytic, m, modes);
    if (study.transient) {
      const transient::RubModel rub = transient::MakeRubModel(m, std::move(modes));
      const auto& speeds = study.transient->speed_profile ? std::vector<double>{study.transient->speed_profile->from_rpm}
                                                          : study.transient->speeds_rpm;
      // One task per speed: idle worker threads pick them up, so a study of few
      // cases and many speeds still uses every core. Each run writes its own
      // slot: the order and the numbers do not depend on scheduling.
      r.transient.resize(speeds.size());
      const transient::TransientConfig own = CaseTransientConfig(study, values);
      std::vector<transient::TransientConfig> configs(speeds.size(), own);
      // The analytic solution of this same case (the study's own, or one
      // swept to the derived frequency when the study has none or its sweep
      // ends below the pinned frequency): the start and the words read it.
      // The whip with the gyroscopic moments at each running speed (whip_at_speed.h).
      if (r.analytic)
        for (double speed : speeds)
          r.analytic->whip_at_speed.emplace_back(speed,
                                                 analytic::WhipAtSpeedHz(*r.analytic, *study.analytic, m, rub.rotor, speed));
      // Only the start may fail the case: the words do without. With several
      // contacts the one-contact analytic model has no start and no words to
      // give (preflight refuses initial.from: analytic; regime_words.h).
      const bool several = !m.more_contacts.empty();
      if (several && own.initial_from_analytic)
        throw std::invalid_argument("analyses.transient.initial.from: analytic starts on one contact's analytic orbit; a "
                                    "model with several contacts starts as default");
      std::optional<analytic::AnalyticCaseResult> a;
      if (!several && r.analytic && (own.initial_from_analytic || r.analytic->whirl.sign_change_hz)) {
        a = *r.analytic;
      } else if (!several) {
        try {
          a = analytic::EvaluateAnalytic(analytic::AnalyticConfig{}, m, rub.rotor);
        } catch (const std::exception&) {
          if (own.initial_from_analytic) throw;
        }
      }
      if (own.initial_from_analytic)
        for (size_t i = 0; i < speeds.size(); ++i) configs[i] = AnalyticStart(own, *a, m, rub.rotor, speeds[i]);
      const auto n = static_cast<long>(speeds.size());
#pragma omp taskloop grainsize(1) default(shared)
      for (long i = 0; i < n; ++i)
        r.transient[static_cast<size_t>(i)] = transient::SimulateRun(rub, configs[static_cast<size_t>(i)], speeds[static_cast<size_t>(i)], stop);
      // Each run in the analytic model's words (regime_words.h).
      const analytic::Receptance s(rub.rotor, m.stator, m.contact.clearance / m.rotor.radius);
      for (auto& t : r.transient) {
        if (t.interrupted) continue;
        t.observed_regime = ObservedRegime(t, a ? a->whirl.sign_change_hz : std::nullopt);
        if (r.analytic) t.expected_regime = ExpectedRegime(*r.analytic, m, s, t.speed_rpm);
      }
    }
  } catch (const std::exception& e) {
    r.failed = true;
    r.error = e.what();
  }
  r.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace studyrun::run
