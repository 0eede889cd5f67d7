// Each stator type's transient against its own analytic model (contract
// section "Stator types"): rolling whirl inside the band, whip at its upper
// edge, on the paper's Jeffcott rotor with a stiff contact.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/analytic/analysis.h"
#include "engine/run/evaluate_case.h"
#include "engine/transient/simulate.h"
#include "tests/test_support.h"

namespace studyrun::transient {
namespace {

// Rolling without slip, Omega = omega r / (C_r + delta): 0.3 %; whip at the analytic frequency: 1 %.
constexpr double kRollingTolerance = 0.003;
constexpr double kWhipTolerance = 0.01;

model::Model Jeffcott(model::Stator stator) {
  auto m = testing::StiffContact(testing::SimpleJeffcott());
  m.stator = std::move(stator);
  return m;
}

analytic::AnalyticCaseResult Analytic(const model::Model& m) {
  analytic::AnalyticConfig config;
  config.max_frequency_hz = 40;
  return analytic::EvaluateAnalytic(config, m);
}

// A run started on the analytic orbit of that speed (analyses.transient.initial.from: analytic).
TransientRunResult RunFromAnalytic(const model::Model& m, double rpm, double duration_s = 10) {
  const auto rotor = model::MakeModalRotor(m.rotor);
  const TransientConfig config = run::AnalyticStart(testing::TransientSettings(duration_s), Analytic(m), m, rotor, rpm);
  return SimulateRun(m, config, rpm);
}

double RollingHz(const model::Model& m, double rpm, const TransientRunResult& r) {
  return rpm / 60 * m.rotor.radius / (m.contact.clearance * r.mean_eccentricity);
}

void ExpectRollingWhirl(const model::Model& m, double rpm) {
  const auto a = Analytic(m);
  ASSERT_FALSE(a.band_rpm.empty());
  ASSERT_GT(rpm, a.band_rpm[0].first);
  ASSERT_LT(rpm, a.band_rpm[0].second);
  const auto r = RunFromAnalytic(m, rpm);
  ASSERT_FALSE(r.failed) << r.error;
  EXPECT_EQ(r.regime, Regime::kBackwardWhirl) << rpm;
  EXPECT_NEAR(-r.precession_hz, RollingHz(m, rpm, r), kRollingTolerance * RollingHz(m, rpm, r)) << rpm;
}

void ExpectWhipAtTheAnalyticFrequency(const model::Model& m, double rpm) {
  const auto a = Analytic(m);
  ASSERT_TRUE(a.whirl.whip_hz);
  ASSERT_GT(rpm, *a.onset_rpm);
  const auto r = RunFromAnalytic(m, rpm);
  ASSERT_FALSE(r.failed) << r.error;
  EXPECT_EQ(r.regime, Regime::kBackwardWhip) << rpm;
  EXPECT_NEAR(-r.precession_hz, *a.whirl.whip_hz, kWhipTolerance * *a.whirl.whip_hz) << rpm;
}

TEST(SealStatorTransient, RollsInsideTheBandAndWhipsAtItsUpperEdge) {
  const auto m = Jeffcott(model::SealStator{139, 3.361e6, 216});
  ExpectRollingWhirl(m, 120);
  ExpectWhipAtTheAnalyticFrequency(m, 400);
}

TEST(MasslessPointMassStatorTransient, RollsInsideTheBandAndWhipsAtItsUpperEdge) {
  // Black's Eq. (13): the stator deflects under the normal and the friction force.
  const auto m = Jeffcott(model::MakePointMassStator(0, 3.361e6, 216));
  ExpectRollingWhirl(m, 100);
  ExpectRollingWhirl(m, 200);
  ExpectWhipAtTheAnalyticFrequency(m, 400);
}

TEST(MasslessPointMassStatorTransient, TheStatorTakesUpTheFrictionForceAlongTheTangent) {
  // In rolling at constant precession the stator's deflection is the contact
  // force over k_s (Eq. 13 at steady state, c_s W << k_s): its tangential part
  // is the friction force, mu* N, not zero as for Yu et al.'s rigid stator.
  const auto m = Jeffcott(model::MakePointMassStator(0, 3.361e6, 216));
  auto config = testing::TransientSettings(10);
  config = run::AnalyticStart(config, Analytic(m), m, model::MakeModalRotor(m.rotor), 200);
  config.store_series = 50;
  const auto r = SimulateRun(m, config, 200);
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_FALSE(r.series.empty());
  const auto& p = r.series.back();
  const std::complex<double> zr(p.rotor_x, p.rotor_y), zs(p.stator_x, p.stator_y);
  const std::complex<double> u = (zr - zs) / std::abs(zr - zs);
  const std::complex<double> local = zs * std::conj(u);  // (x_n + j y) in the contact frame
  EXPECT_NEAR(local.real(), p.normal_force / 3.361e6, 1e-3 * p.normal_force / 3.361e6);
  EXPECT_GT(std::abs(local.imag()), 0.01 * std::abs(local.real()));  // friction deflects it
}

TEST(MasslessPointMassStatorTransient, WithoutDampingAndWithFixedFrictionItsPositionIsAlgebraic) {
  // Black's own model: f = mu N in a fixed direction, k_s Z_s = (N + j mu N) e^{j gamma}
  // (Eq. 13). The undamped stator sits there at every instant.
  auto m = Jeffcott(model::MakePointMassStator(0, 3.361e6, 0));
  m.contact.friction_direction = model::FrictionDirection::kFixed;
  auto config = testing::TransientSettings(1.0);
  config.store_series = 200;
  const auto r = SimulateRun(m, config, 150);
  ASSERT_FALSE(r.series.empty()) << r.error;
  int in_contact = 0;
  for (const auto& p : r.series) {
    if (p.normal_force <= 0) continue;
    ++in_contact;
    const std::complex<double> zr(p.rotor_x, p.rotor_y), zs(p.stator_x, p.stator_y);
    const std::complex<double> u = (zr - zs) / std::abs(zr - zs);
    const std::complex<double> expected = std::complex<double>(p.normal_force, m.contact.friction * p.normal_force) * u / 3.361e6;
    EXPECT_NEAR(std::abs(zs - expected), 0, 1e-9 * std::abs(expected)) << p.t_s;
  }
  EXPECT_GT(in_contact, 10);
  // The slip-dependent law without damping is refused, with the reason.
  auto slip = m;
  slip.contact.friction_direction = model::FrictionDirection::kSlip;
  const auto refused = SimulateRun(slip, testing::TransientSettings(1.0), 150);
  EXPECT_TRUE(refused.failed);
  EXPECT_NE(refused.error.find("stator.damping > 0"), std::string::npos) << refused.error;
}

TEST(RotorOnlyStatorTransient, RollsOnTheRadiusOfEquation17) {
  // Yu et al.'s Eq. (17): |Z_r| = R = k C_r |alpha|^2 / (Re alpha + k |alpha|^2),
  // k the stator spring in series with the contact's.
  const double ks = 3.361e6;
  const auto m = Jeffcott(model::MakeRotorOnlyStator(ks));
  const double k = ks * m.contact.stiffness / (ks + m.contact.stiffness);
  const analytic::Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  for (double rpm : {100.0, 200.0}) {
    const auto r = RunFromAnalytic(m, rpm);
    ASSERT_FALSE(r.failed) << r.error;
    ASSERT_EQ(r.regime, Regime::kBackwardWhirl) << rpm;
    const auto alpha = s.Backward(-2 * M_PI * r.precession_hz);
    const double radius = k * m.contact.clearance * std::norm(alpha) / (alpha.real() + k * std::norm(alpha));
    EXPECT_NEAR(r.mean_eccentricity * m.contact.clearance, radius, 1e-3 * radius) << rpm;
  }
}

model::Stator Nested() {
  return model::NestedStator{{{139, 3.361e6, 216}, {400, 8e6, 900}}};
}

TEST(NestedStatorTransient, CarriesEveryLayerRollsInsideTheBandAndWhipsAtItsUpperEdge) {
  const auto m = Jeffcott(Nested());
  ExpectRollingWhirl(m, 120);
  ExpectWhipAtTheAnalyticFrequency(m, 400);
}

TEST(ModalStatorTransient, OneModeRunsAsThePointMassStator) {
  const double ms = 139, ks = 3.361e6, cs = 216;
  model::ModalStator modal;
  modal.modes = {{std::sqrt(ks / ms) / (2 * M_PI), ms, cs / (2 * std::sqrt(ks * ms))}};
  const auto a = RunFromAnalytic(Jeffcott(model::MakePointMassStator(ms, ks, cs)), 120), b = RunFromAnalytic(Jeffcott(modal), 120);
  ASSERT_FALSE(a.failed || b.failed) << a.error << b.error;
  EXPECT_EQ(a.regime, b.regime);
  EXPECT_NEAR(b.precession_hz, a.precession_hz, 1e-7 * std::abs(a.precession_hz));
  EXPECT_NEAR(b.mean_eccentricity, a.mean_eccentricity, 1e-7);
}

TEST(ModalStatorTransient, TwoModesRollInsideTheBandAndWhipAtItsUpperEdge) {
  model::ModalStator modal;
  modal.modes = {{24.7, 139, 0.02}, {60, 40, 0.03}};
  const auto m = Jeffcott(modal);
  ExpectRollingWhirl(m, 120);
  ExpectWhipAtTheAnalyticFrequency(m, 400);
}

TEST(ContactComplianceTransient, TheAnalyticRollingOrbitIsTheOneTheTransientRollsOn) {
  // A soft linear contact (k_L = 1e7 N/m, a third of k_s): the transient rolls
  // at C_r + delta > C_r. With contact_compliance the analytic model puts the
  // same precession on the same orbit radius and the same running speed.
  auto m = testing::SimpleJeffcott();
  m.contact.stiffness = 1e7;
  const double rpm = 150;
  const auto r = SimulateRun(m, testing::TransientSettings(10), rpm);
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_EQ(r.regime, Regime::kBackwardWhirl);
  ASSERT_GT(r.mean_eccentricity, 1.01);  // visibly beyond the clearance
  analytic::AnalyticConfig config;
  config.contact_compliance = true;
  const analytic::Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  const auto normal = analytic::NormalComplianceOf(config, m);
  const auto n = normal.RollingForce(s.Backward(-2 * M_PI * r.precession_hz));
  ASSERT_TRUE(n);
  const double radius = m.contact.clearance + normal.Deflection(*n);
  EXPECT_NEAR(r.mean_eccentricity * m.contact.clearance, radius, 2e-3 * radius);
  EXPECT_NEAR(analytic::RollingSpeedRpm(-r.precession_hz, radius, m.rotor.radius), rpm, 3e-3 * rpm);
  // The rigid model's speed for that precession is off by the whole deflection.
  EXPECT_LT(analytic::RollingSpeedRpm(-r.precession_hz, m.contact.clearance, m.rotor.radius), rpm / r.mean_eccentricity * 1.001);
}

}  // namespace
}  // namespace studyrun::transient
