// The nonlinear transient against the analytic model and closed forms.
#include "engine/transient/simulate.h"

#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "engine/analytic/receptance.h"
#include "engine/analytic/synchronous.h"
#include "engine/analytic/whirl_bands.h"
#include "engine/transient/dormand_prince.h"
#include "engine/transient/spectrum.h"
#include "tests/test_support.h"

namespace studyrun::transient {
namespace {

using studyrun::testing::SimpleJeffcott;
using studyrun::testing::SimpleShaft;

// Table 1's numerical column agrees with the analytic one; the contract asks 1 %.
constexpr double kWhipTolerance = 0.01;
// Rolling without slip, Omega = omega r / (C_r + delta): 0.3 %.
constexpr double kRollingTolerance = 0.003;
// Converged: halving tolerances or the sgn regularisation moves precession < 0.1 %.
constexpr double kConvergenceTolerance = 0.001;

TransientConfig Config(double duration_s = 10, double precession_hz = -5) {
  return testing::TransientSettings(duration_s, precession_hz);
}
model::Model Stiff(model::Model m) { return testing::StiffContact(std::move(m)); }

double AnalyticWhipHz(const model::Model& m) {
  const analytic::Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  return *analytic::AnalyzeWhirl(s, m.contact.friction, 50).whip_hz;
}

// Whip builds up over tens of seconds (the amplitude grows until the normal
// force settles): judge its frequency over 30-40 s.
TransientConfig WhipConfig() { return Config(40); }

// Rolling rate at the observed mean contact distance [Hz].
double RollingHz(const model::Model& m, double speed_rpm, const TransientRunResult& r) {
  return speed_rpm / 60 * m.rotor.radius / (m.contact.clearance * r.mean_eccentricity);
}

TEST(TransientTable1, SimpleShaftSevenModesWhipsAtTheAnalyticWhipFrequency) {
  for (double b : {6.02, 3.01}) {
    const auto m = Stiff(SimpleShaft(7, b));
    const double whip = AnalyticWhipHz(m);
    const auto r = SimulateRun(m, WhipConfig(), 360);
    ASSERT_FALSE(r.failed) << r.error;
    EXPECT_EQ(r.regime, Regime::kBackwardWhip) << "b=" << b;
    EXPECT_NEAR(-r.precession_hz, whip, kWhipTolerance * whip) << "b=" << b;
    EXPECT_NEAR(-r.spectrum_backward_hz, whip, kWhipTolerance * whip) << "b=" << b;
    EXPECT_NEAR(r.dominant_hz, r.spectrum_backward_hz, 1e-12);
    EXPECT_GT(r.slip_ratio, kWhirlSlipRatio);
  }
}

TEST(TransientTable1, SimpleShaftInsideTheFirstBandRollsWithoutSlip) {
  const auto m = Stiff(SimpleShaft(7, 6.02));
  const auto r = SimulateRun(m, Config(), 180);  // 6 Hz rolling, inside 2.53 - 7.78 Hz
  ASSERT_FALSE(r.failed) << r.error;
  EXPECT_EQ(r.regime, Regime::kBackwardWhirl);
  EXPECT_NEAR(-r.precession_hz, RollingHz(m, 180, r), kRollingTolerance * RollingHz(m, 180, r));
  EXPECT_LT(std::abs(r.slip_ratio), 0.01);
  EXPECT_DOUBLE_EQ(r.contact_fraction, 1.0);
}

TEST(TransientJeffcott, PointMassStatorWhirlsRollsAndWhipsAsTheAnalyticModelSays) {
  const auto m = Stiff(SimpleJeffcott());
  const double whip = AnalyticWhipHz(m);  // 8.30 Hz, onset 249 rpm; band from 75.8 rpm
  const auto whirl = SimulateRun(m, Config(), 120);
  EXPECT_EQ(whirl.regime, Regime::kBackwardWhirl);
  EXPECT_NEAR(-whirl.precession_hz, RollingHz(m, 120, whirl), kRollingTolerance * RollingHz(m, 120, whirl));
  const auto whipping = SimulateRun(m, WhipConfig(), 400);
  EXPECT_EQ(whipping.regime, Regime::kBackwardWhip);
  EXPECT_NEAR(-whipping.precession_hz, whip, kWhipTolerance * whip);
  const auto below = SimulateRun(m, Config(), 50);
  EXPECT_EQ(below.regime, Regime::kNoContact);
  EXPECT_DOUBLE_EQ(below.contact_fraction, 0.0);
}

TEST(TransientJeffcott, RotorOnlyStatorRollsInsideTheBandAndRollsOutwardAboveIt) {
  auto m = Stiff(SimpleJeffcott());
  m.stator = model::MakeRotorOnlyStator(testing::PointMass(m.stator).stiffness);  // Yu et al.'s Eq. (17): k_s in series with the contact
  const auto whirl = SimulateRun(m, Config(), 100);
  ASSERT_FALSE(whirl.failed) << whirl.error;
  EXPECT_EQ(whirl.regime, Regime::kBackwardWhirl);
  EXPECT_NEAR(-whirl.precession_hz, RollingHz(m, 100, whirl), kRollingTolerance * RollingHz(m, 100, whirl));
  // Above the band (its edge at 263 rpm) there is no whip: as Eq. (17)
  // predicts, the rotor rolls on an ever larger radius, its precession
  // climbing towards the band's upper edge sqrt((k + k_s) / m), where the
  // rolling amplitude diverges; past 50 clearances the run is recorded as failed.
  const double whip = AnalyticWhipHz(m);
  double previous_radius = whirl.mean_eccentricity, previous_hz = -whirl.precession_hz;
  for (double rpm : {300.0, 600.0, 1200.0}) {
    const auto r = SimulateRun(m, Config(), rpm);
    if (r.failed) {
      EXPECT_NE(r.error.find("diverged"), std::string::npos) << r.error;
      continue;
    }
    EXPECT_GT(r.mean_eccentricity, previous_radius) << rpm;
    EXPECT_GT(-r.precession_hz, previous_hz) << rpm;
    EXPECT_LT(-r.precession_hz, whip) << rpm;
    previous_radius = r.mean_eccentricity;
    previous_hz = -r.precession_hz;
  }
  EXPECT_GT(previous_radius, 1.5);
}

TEST(TransientConvergence, HalvingTolerancesAndRegularisationMovesPrecessionLessThanATenthOfAPercent) {
  const auto m = Stiff(SimpleShaft(7, 6.02));
  for (double rpm : {180.0, 360.0}) {  // a whirl and a whip
    const auto base = SimulateRun(m, Config(), rpm);
    auto tight = Config();
    tight.relative_tolerance /= 2;
    tight.absolute_tolerance /= 2;
    auto fine = m;
    fine.contact.slip_velocity /= 2;
    const auto r_tol = SimulateRun(m, tight, rpm), r_reg = SimulateRun(fine, Config(), rpm);
    EXPECT_NEAR(r_tol.precession_hz, base.precession_hz, kConvergenceTolerance * std::abs(base.precession_hz)) << rpm;
    EXPECT_NEAR(r_reg.precession_hz, base.precession_hz, kConvergenceTolerance * std::abs(base.precession_hz)) << rpm;
  }
}

TEST(TransientFriction, BlacksFixedDirectionForceDoesNotSettleIntoWhirl) {
  auto m = Stiff(SimpleShaft(7, 6.02));
  m.contact.friction_direction = model::FrictionDirection::kFixed;
  const auto r = SimulateRun(m, Config(), 180);
  EXPECT_NE(r.regime, Regime::kBackwardWhirl);
  EXPECT_TRUE(r.failed) << Name(r.regime);  // the constant backward drive pumps the motion without bound
  EXPECT_NE(r.error.find("diverged"), std::string::npos) << r.error;
}

// Every force model: linear and Hunt-Crossley, point-mass and rotor-only stator.
class ContactLaws : public ::testing::TestWithParam<std::tuple<model::ContactLaw, double>> {};

TEST_P(ContactLaws, WhirlObeysRollingKinematics) {
  auto m = SimpleJeffcott();
  const auto [law, stator_mass] = GetParam();
  m.contact.law = law;
  m.contact.stiffness = law == model::ContactLaw::kLinear ? 1e8 : 1e11;  // N/m, N/m^1.5
  if (stator_mass == 0) m.stator = model::MakeRotorOnlyStator(testing::PointMass(m.stator).stiffness);
  const auto r = SimulateRun(m, Config(), 150);
  ASSERT_FALSE(r.failed) << r.error;
  EXPECT_EQ(r.regime, Regime::kBackwardWhirl);
  EXPECT_GT(r.mean_eccentricity, 1.0);
  EXPECT_NEAR(-r.precession_hz, RollingHz(m, 150, r), kRollingTolerance * RollingHz(m, 150, r));
}

INSTANTIATE_TEST_SUITE_P(All, ContactLaws,
                         ::testing::Combine(::testing::Values(model::ContactLaw::kLinear, model::ContactLaw::kHuntCrossley),
                                            ::testing::Values(139.0, 0.0)),
                         [](const auto& param_info) {
                           return std::string(model::ToString(std::get<0>(param_info.param))) +
                                  (std::get<1>(param_info.param) > 0 ? "_point_mass_stator" : "_rotor_only_stator");
                         });

// Black's imbalanced Jeffcott rotor (tests/test_support.h) with a stiff contact.
model::Model ImbalancedJeffcott() { return Stiff(testing::ImbalancedJeffcott()); }

TEST(SynchronousRub, ImbalanceNearTheCriticalSpeedEndsInForwardRubWithBlacksNormalForce) {
  const auto m = ImbalancedJeffcott();
  const analytic::Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  const auto w = analytic::AnalyzeWhirl(s, m.contact.friction, 50);
  ASSERT_TRUE(w.bands.empty()) << "friction must be below the whirl threshold";
  for (double rpm : {150.0, 160.0}) {
    const auto solutions = analytic::SolveSynchronousRub(s, rpm * M_PI / 30, m.rotor.imbalance, m.contact.clearance,
                                                         m.contact.friction);
    ASSERT_FALSE(solutions.empty()) << rpm;
    const auto r = SimulateRun(m, Config(20, rpm / 60), rpm);
    ASSERT_FALSE(r.failed) << r.error;
    EXPECT_EQ(r.regime, Regime::kForwardRub) << rpm;
    EXPECT_NEAR(r.precession_hz, rpm / 60, 1e-3 * rpm / 60) << rpm;
    EXPECT_NEAR(r.mean_normal_force_n, solutions.front().normal_force_n, 0.02 * solutions.front().normal_force_n) << rpm;
  }
}

TEST(SynchronousRub, BelowTheSolutionsSpeedRangeThereIsNoContact) {
  const auto m = ImbalancedJeffcott();
  const analytic::Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  EXPECT_TRUE(analytic::SolveSynchronousRub(s, 120 * M_PI / 30, m.rotor.imbalance, m.contact.clearance, m.contact.friction)
                  .empty());
  auto config = Config(20, 2);
  config.initial_eccentricity = 0.9;
  const auto r = SimulateRun(m, config, 120);
  EXPECT_EQ(r.regime, Regime::kNoContact);
}

TEST(Regime, FollowsTheContractRules) {
  EXPECT_EQ(ClassifyRegime(0.5, -7, 0.3), Regime::kPartialRub);
  EXPECT_EQ(ClassifyRegime(1.0, 2.5, 1.5), Regime::kForwardRub);
  EXPECT_EQ(ClassifyRegime(1.0, -6, 0.01), Regime::kBackwardWhirl);
  EXPECT_EQ(ClassifyRegime(0.995, -7.7, 0.3), Regime::kBackwardWhip);
}

}  // namespace
}  // namespace studyrun::transient
