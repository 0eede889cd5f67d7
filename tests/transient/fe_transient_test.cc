// The nonlinear transient on finite-element rotors: rolling kinematics and
// the analytic whip frequency, for the simple shaft through the FE path and
// for a rotor whose modes couple through bearing damping and gyroscopics.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/analytic/analysis.h"
#include "engine/model/paper_models.h"
#include "engine/transient/simulate.h"
#include "tests/test_support.h"

namespace studyrun::transient {
namespace {

using testing::StiffContact;
TransientConfig Config(double duration_s, double precession_hz = -5) {
  return testing::TransientSettings(duration_s, precession_hz);
}

double AnalyticWhipHz(const model::Model& m) { return *analytic::EvaluateAnalytic({50, 0, {}}, m).whirl.whip_hz; }

TEST(FiniteElementTransient, SimpleShaftRollsInsideTheBandAndWhipsAtTheAnalyticFrequency) {
  const model::Model m = StiffContact(model::PaperSimpleShaftFe(7, 6.02, 40));
  const auto whirl = SimulateRun(m, Config(10), 180);  // 6 Hz rolling, inside 2.53 - 7.78 Hz
  ASSERT_FALSE(whirl.failed) << whirl.error;
  EXPECT_EQ(whirl.regime, Regime::kBackwardWhirl);
  const double rolling_hz = 180.0 / 60 * m.rotor.radius / (m.contact.clearance * whirl.mean_eccentricity);
  EXPECT_NEAR(-whirl.precession_hz, rolling_hz, 0.003 * rolling_hz);  // Omega = omega r / (C_r + delta)
  const double whip = AnalyticWhipHz(m);
  const auto r = SimulateRun(m, Config(40), 360);
  ASSERT_FALSE(r.failed) << r.error;
  EXPECT_EQ(r.regime, Regime::kBackwardWhip);
  EXPECT_NEAR(-r.precession_hz, whip, 0.01 * whip);
}

TEST(FiniteElementTransient, CoupledRotorWhipsAtTheCoupledAnalyticFrequency) {
  // Damped bearings (non-proportional: a full modal damping matrix) and
  // gyroscopic moments at the running speed: the transient carries the
  // coupling at its current speed, the analytic model at the rolling speed.
  model::Model m = StiffContact(model::PaperSimpleShaftFe(5, 6.02, 24, model::BeamTheory::kTimoshenko, 0.005));
  studyrun::testing::Fe(m.rotor).disks = {{6.02, 400, 150, 75}};
  studyrun::testing::Fe(m.rotor).bearings = {{0, 1e12, 2e4}, {12.04, 1e12, 2e4}};
  studyrun::testing::Fe(m.rotor).gyroscopic = true;
  const double whip = AnalyticWhipHz(m);
  const double onset_rpm = whip * m.contact.clearance / m.rotor.radius * 60;
  const auto r = SimulateRun(m, Config(40, -whip), 1.5 * onset_rpm);
  ASSERT_FALSE(r.failed) << r.error;
  EXPECT_EQ(r.regime, Regime::kBackwardWhip);
  EXPECT_NEAR(-r.precession_hz, whip, 0.01 * whip);
}

}  // namespace
}  // namespace studyrun::transient
