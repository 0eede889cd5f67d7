// What a case stores besides the headline numbers: friction curves, time
// series, the precession track of a varying speed, and the free spin.
#include "engine/run/evaluate_case.h"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/analytic/analysis.h"
#include "engine/analytic/receptance.h"
#include "engine/analytic/whirl_bands.h"
#include "engine/model/modal_rotor.h"
#include "engine/transient/simulate.h"
#include "tests/test_support.h"

namespace studyrun::run {
namespace {

using analytic::AnalyticConfig;
using analytic::EvaluateAnalytic;
using results::CaseResult;
using study::Study;
using transient::SeriesPoint;
using transient::SpeedProfile;
using transient::TransientConfig;

using studyrun::testing::SimpleShaft;

TEST(FrictionCurve, StoresMuStarAtEvenlySpacedFrequencies) {
  AnalyticConfig config;
  config.max_frequency_hz = 50;
  config.curve_points = 500;
  const auto m = SimpleShaft(7, 3.01);
  const auto r = EvaluateAnalytic(config, m);
  ASSERT_EQ(r.curve.size(), 500u);
  EXPECT_DOUBLE_EQ(r.curve.back().frequency_hz, 50.0);
  const analytic::Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  for (const auto& p : r.curve) {
    EXPECT_NEAR(p.frequency_hz / 0.1, std::round(p.frequency_hz / 0.1), 1e-9);
    EXPECT_DOUBLE_EQ(p.mu_required, analytic::RequiredFriction(s, p.frequency_hz));
    EXPECT_DOUBLE_EQ(p.mu_required, -p.im_s / p.re_s);
  }
}

TransientConfig Short(double duration) {
  TransientConfig c;
  c.duration_s = duration;
  c.initial_eccentricity = 1.0005;
  c.initial_precession_hz = -5;
  return c;
}

TEST(Series, StoresEvenlySpacedStatesOfTheWholeRun) {
  auto config = Short(2);
  config.store_series = 400;
  auto m = SimpleShaft(3, 6.02);
  m.contact.stiffness = 1e9;
  const auto r = transient::SimulateRun(m, config, 180);
  ASSERT_EQ(r.series.size(), 400u);
  EXPECT_DOUBLE_EQ(r.series[0].t_s, 0.0);
  EXPECT_NEAR(r.series[1].t_s, 0.005, 1e-12);
  // At t = 0 the contact point sits at 1.0005 C_r on the x axis.
  EXPECT_NEAR(r.series[0].rotor_x, 1.0005 * m.contact.clearance, 1e-12);
  EXPECT_NEAR(r.series[0].speed_rpm, 180, 1e-9);
  for (const auto& p : r.series) EXPECT_GE(p.normal_force, 0);
}

TEST(SpeedProfile, RampsTheSpeedAndTracksThePrecessionOverTheRun) {
  auto config = Short(20);
  config.speed_profile = SpeedProfile{300, 100};
  auto m = SimpleShaft(7, 6.02);
  m.contact.stiffness = 1e9;
  const auto r = transient::SimulateRun(m, config, 300);
  ASSERT_FALSE(r.failed) << r.error;
  EXPECT_NEAR(r.end_speed_rpm, 100, 1e-6);
  ASSERT_EQ(r.track.size(), 100u);  // automatic: 100 windows when the speed varies
  EXPECT_NEAR(r.track.front().speed_rpm, 299, 0.01);
  EXPECT_NEAR(r.track.back().speed_rpm, 101, 0.01);
  // Late in the ramp (well inside the whirl band) the rotor rolls:
  // Omega = omega r / C_r within the contact deflection.
  const auto& late = r.track.back();
  EXPECT_NEAR(-late.precession_hz, late.speed_rpm / 60 * 2, 0.02 * late.speed_rpm / 30);
}

TEST(FreeSpin, FrictionTorqueDeceleratesTheRotorByItsImpulse) {
  // No drive torque: I domega/dt = -r f, f = mu N tanh(V_t / v_s).
  auto config = Short(10);
  config.store_series = 40000;  // 4 kHz: resolves the contact ringing in N
  auto m = SimpleShaft(7, 6.02);
  m.contact.stiffness = 1e9;
  m.rotor.polar_inertia = 2e4;  // kg m^2: slows the whip noticeably, not to a stop
  const auto r = transient::SimulateRun(m, config, 360);
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_EQ(r.series.size(), 40000u);
  double impulse = 0;  // integral of r f dt, trapezoidal over the series
  auto torque = [&](const SeriesPoint& p) {
    return m.rotor.radius * m.contact.friction * p.normal_force * std::tanh(p.slip_velocity / m.contact.slip_velocity);
  };
  for (size_t i = 1; i < r.series.size(); ++i)
    impulse += 0.5 * (torque(r.series[i - 1]) + torque(r.series[i])) * (r.series[i].t_s - r.series[i - 1].t_s);
  const double drop_rad_s = (r.series.front().speed_rpm - r.series.back().speed_rpm) * 2 * M_PI / 60;
  EXPECT_GT(drop_rad_s, 1.0);
  EXPECT_NEAR(drop_rad_s, impulse / m.rotor.polar_inertia, 0.03 * drop_rad_s);
}

TEST(EvaluateCase, AnInvalidModelFailsTheCaseWithItsReasonInsteadOfThrowing) {
  Study s;
  s.analytic = AnalyticConfig{};
  const model::CaseValues values{model::DefaultParameters(), {}};  // rotor.type and friends unset
  const CaseResult r = EvaluateCase(s, values);
  EXPECT_TRUE(r.failed);
  EXPECT_NE(r.error.find("is required"), std::string::npos) << r.error;
}

TEST(EvaluateCase, TooManyModesForTheTransientFailsThatRunOnly) {
  Study s;
  s.analytic = AnalyticConfig{};
  s.transient = Short(1);
  s.transient->speeds_rpm = {100};
  auto m = SimpleShaft(40, 6.02);
  const auto r = transient::SimulateRun(m, *s.transient, 100);
  EXPECT_TRUE(r.failed);
  EXPECT_STREQ(transient::Name(r.regime), "failed");
  EXPECT_NE(r.error.find("at most 32 modes"), std::string::npos) << r.error;
}

TEST(AnalyticStart, WhipFromTheAnalyticOrbitLandsInSecondsWhereTheDefaultStartNeedsTens) {
  // The simple shaft, 7 modes at mid-span, 360 rpm (above the whip onset).
  // From the default start whip builds up over tens of seconds (the rotor and
  // stator amplitude grow to ~1.4 m); from the analytic whip orbit it is
  // there at once. Measured: 5 s runs give -7.655 Hz (default) and -7.775 Hz
  // (analytic) against the analytic 7.7766 Hz.
  model::Model m = testing::SimpleShaft(7, 6.02);
  m.contact.stiffness = 1e9;
  const model::ModalRotor rotor = model::MakeModalRotor(m.rotor);
  const analytic::AnalyticCaseResult a = analytic::EvaluateAnalytic({50, 0, {}}, m, rotor);
  transient::TransientConfig c;
  c.duration_s = 5;
  c.settle_fraction = 0.75;
  c.initial_precession_hz = -5;
  const transient::RubModel rub = transient::MakeRubModel(m, rotor);
  const auto plain = transient::SimulateRun(rub, c, 360);
  c.initial_from_analytic = true;
  const transient::TransientConfig started = AnalyticStart(c, a, m, rotor, 360);
  ASSERT_TRUE(started.orbit_start.has_value());
  const auto from_orbit = transient::SimulateRun(rub, started, 360);
  const double whip = *a.whirl.whip_hz;
  EXPECT_EQ(from_orbit.regime, transient::Regime::kBackwardWhip);
  EXPECT_NEAR(-from_orbit.precession_hz, whip, 1e-3 * whip);
  EXPECT_GT(std::abs(-plain.precession_hz - whip), 5e-3 * whip);  // the default start has not got there yet
  // The orbit's normal force is the one the run settles to (within 1 %).
  EXPECT_NEAR(from_orbit.mean_normal_force_n, started.orbit_start->normal_force_n, 0.01 * started.orbit_start->normal_force_n);
  // Inside the band the start is the rolling orbit, below it the given start.
  EXPECT_NEAR(AnalyticStart(c, a, m, rotor, 180).initial_precession_hz, -180.0 / 60 * m.rotor.radius / m.contact.clearance, 1e-12);
  EXPECT_FALSE(AnalyticStart(c, a, m, rotor, 20).orbit_start.has_value());
}

TEST(AnalyticStart, WithContactComplianceStartsOnTheCompliantOrbitAndRolls) {
  // Issue 19, item 9: the Jeffcott rotor on a 1e7 N/m contact, analysed with
  // its compliance: the band's speeds run from 75.8 rpm to inf (the orbit
  // diverges at 7.529 Hz). At 235 rpm the rigid kinematics put the start at
  // omega r / C_r = 7.83 Hz, past the band: the run ended no_contact. The
  // start must be the compliant orbit, Omega (C_r + delta(N)) = omega r.
  model::Model m = testing::SimpleJeffcott();
  m.contact.stiffness = 1e7;
  const model::ModalRotor rotor = model::MakeModalRotor(m.rotor);
  AnalyticConfig config;
  config.max_frequency_hz = 20;
  config.contact_compliance = true;
  const analytic::AnalyticCaseResult a = EvaluateAnalytic(config, m, rotor);
  ASSERT_EQ(a.band_rpm.size(), 1u);
  const double rpm = 235;
  ASSERT_GT(rpm / 60 * m.rotor.radius / m.contact.clearance, a.whirl.bands[0].high_hz);  // the rigid start: outside
  transient::TransientConfig c;
  c.duration_s = 4;
  c.initial_from_analytic = true;
  const transient::TransientConfig started = AnalyticStart(c, a, m, rotor, rpm);
  ASSERT_TRUE(started.orbit_start.has_value());
  // Rolling kinematics on the compliant orbit: |e| = C_r + N / k_c (in series
  // with the stator along the normal).
  const double omega_hz = -started.initial_precession_hz, n = started.orbit_start->normal_force_n;
  const double radius = m.contact.clearance + n / m.contact.stiffness;
  EXPECT_NEAR(omega_hz * radius, rpm / 60 * m.rotor.radius, 1e-9 * omega_hz * radius);
  EXPECT_LT(omega_hz, a.whirl.bands[0].high_hz);
  EXPECT_GT(omega_hz, a.whirl.bands[0].low_hz);
  const auto run = transient::SimulateRun(transient::MakeRubModel(m, rotor), started, rpm);
  EXPECT_EQ(run.regime, transient::Regime::kBackwardWhirl);
  // It stays on that orbit: the precession and normal force settle where the
  // analytic orbit puts them (measured 5.9634 Hz against 5.96 Hz; 139 kN).
  EXPECT_NEAR(-run.precession_hz, omega_hz, 2e-3 * omega_hz);
  EXPECT_NEAR(run.mean_normal_force_n, n, 0.01 * n);
  EXPECT_NEAR(run.mean_eccentricity, radius / m.contact.clearance, 2e-3 * radius / m.contact.clearance);
  // The rigid analysis keeps the rigid kinematics (the results it gave).
  config.contact_compliance = false;
  const auto rigid = EvaluateAnalytic(config, m, rotor);
  EXPECT_EQ(AnalyticStart(c, rigid, m, rotor, 150).initial_precession_hz, -150.0 / 60 * m.rotor.radius / m.contact.clearance);
}

}  // namespace
}  // namespace studyrun::run
