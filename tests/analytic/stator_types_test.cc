// The stator types' analytic models (contract section "Stator types")
// against closed forms on the paper's Jeffcott rotor (m = 1171 kg,
// k = 2.832e5 N/m, c = 182 N s/m, mu = 0.25).
#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include "engine/analytic/analysis.h"
#include "engine/analytic/receptance.h"
#include "engine/analytic/whirl_bands.h"
#include "engine/model/modal_rotor.h"
#include "tests/test_support.h"

namespace studyrun::analytic {
namespace {

constexpr double kTwoPi = 2 * M_PI;
// Band edges are refined to ~1e-14; closed forms are exact: 1e-9 relative.
constexpr double kClosedForm = 1e-9;

model::Model Jeffcott(model::Stator stator) {
  auto m = testing::SimpleJeffcott();
  m.stator = std::move(stator);
  return m;
}

WhirlAnalysis Analyze(const model::Model& m, double max_hz = 50) {
  AnalyticConfig config;
  config.max_frequency_hz = max_hz;
  return EvaluateAnalytic(config, m).whirl;
}

// Two analyses with the same bands (edges within `relative`), and the same whip when both have one.
void ExpectSameBands(const WhirlAnalysis& a, const WhirlAnalysis& b, double relative) {
  ASSERT_EQ(a.bands.size(), b.bands.size());
  for (size_t k = 0; k < a.bands.size(); ++k) {
    EXPECT_NEAR(a.bands[k].low_hz, b.bands[k].low_hz, relative * b.bands[k].low_hz) << "band " << k + 1;
    EXPECT_NEAR(a.bands[k].high_hz, b.bands[k].high_hz, relative * b.bands[k].high_hz) << "band " << k + 1;
  }
  ASSERT_EQ(a.whip_hz.has_value(), b.whip_hz.has_value());
  if (a.whip_hz) {
    EXPECT_NEAR(*a.whip_hz, *b.whip_hz, relative * *b.whip_hz);
  }
}

Receptance Receptances(const model::Model& m) {
  return Receptance(model::MakeModalRotor(m.rotor), m.stator, m.contact.clearance / m.rotor.radius);
}

TEST(RotorOnlyStator, JeffcottBandIsMuStarEqualsMuUpToTheDivergenceAtSqrtKPlusKsOverM) {
  const double ks = 3.361e6;
  const auto m = Jeffcott(model::MakeRotorOnlyStator(ks));
  const auto& j = studyrun::testing::Jeffcott(m.rotor);
  const double mu = m.contact.friction;
  // Yu et al.'s Eq. (17) in steady rolling: mu* = -Im alpha / Re alpha = c W / (m W^2 - k) ...
  const auto s = Receptances(m);
  for (double hz : {3.0, 5.0, 8.0}) {
    const double w = kTwoPi * hz;
    EXPECT_NEAR(RequiredFriction(s, hz), j.damping * w / (j.mass * w * w - j.stiffness), 1e-12);
  }
  // ... so the band starts where mu m W^2 - c W - mu k = 0 and ends where the
  // rolling amplitude R = k_s C_r |alpha|^2 / (Re alpha + k_s |alpha|^2)
  // diverges: k - m W^2 + k_s = 0, whatever the damping.
  const double low = (j.damping + std::sqrt(j.damping * j.damping + 4 * mu * mu * j.mass * j.stiffness)) / (2 * mu * j.mass);
  const double high = std::sqrt((j.stiffness + ks) / j.mass);
  const auto w = Analyze(m);
  ASSERT_EQ(w.bands.size(), 1u);
  EXPECT_NEAR(w.bands[0].low_hz, low / kTwoPi, kClosedForm * low / kTwoPi);
  EXPECT_NEAR(w.bands[0].high_hz, high / kTwoPi, kClosedForm * high / kTwoPi);
  ASSERT_TRUE(w.whip_hz);
  EXPECT_DOUBLE_EQ(*w.whip_hz, w.bands[0].high_hz);
  // The threshold is the lowest mu* where an orbit exists: at the divergence.
  ASSERT_TRUE(w.friction_threshold);
  EXPECT_NEAR(*w.friction_threshold, j.damping * high / (j.mass * high * high - j.stiffness), 1e-6);
  // The derived sweep reaches past the edge.
  EXPECT_GT(DerivedMaxFrequencyHz(model::MakeModalRotor(m.rotor), m.stator), high / kTwoPi);
}

TEST(RotorOnlyStator, RollingRadiusFollowsEquation17AndGrowsWithoutBoundTowardsTheEdge) {
  const double ks = 3.361e6;
  const auto m = Jeffcott(model::MakeRotorOnlyStator(ks));
  const auto s = Receptances(m);
  NormalCompliance normal;
  normal.springs = 1 / ks;
  normal.clearance = m.contact.clearance;
  const double edge = std::sqrt((studyrun::testing::Jeffcott(m.rotor).stiffness + ks) / studyrun::testing::Jeffcott(m.rotor).mass);
  double previous = 0;
  for (double f : {0.5, 0.9, 0.99, 0.999}) {
    const Complex alpha = s.Backward(f * edge);
    const double r = ks * m.contact.clearance * std::norm(alpha) / (alpha.real() + ks * std::norm(alpha));
    const auto n = normal.RollingForce(alpha);
    ASSERT_TRUE(n) << f;
    EXPECT_NEAR(m.contact.clearance + normal.Deflection(*n), r, 1e-12 * r) << f;
    EXPECT_GT(r, previous);
    previous = r;
  }
  EXPECT_GT(previous, 100 * m.contact.clearance);
  EXPECT_FALSE(normal.RollingForce(s.Backward(1.001 * edge)));  // beyond the edge: no orbit
}

// Black's massless stator (Eq. 13): S = alpha + 1 / (k_s + j c_s W).
TEST(MasslessPointMassStator, WhipIsWhereReSCrossesZero) {
  const double ks = 3.361e6;
  const auto m = Jeffcott(model::MakePointMassStator(0, ks, 0));
  const auto& j = studyrun::testing::Jeffcott(m.rotor);
  // Re S = 0: (k - m W^2)^2 + c^2 W^2 + k_s (k - m W^2) = 0, a quadratic in x = W^2:
  // m^2 x^2 + (c^2 - 2 k m - k_s m) x + k^2 + k_s k = 0; the larger root (the upward crossing).
  const double a = j.mass * j.mass, b = j.damping * j.damping - 2 * j.stiffness * j.mass - ks * j.mass,
               c = j.stiffness * j.stiffness + ks * j.stiffness;
  const double x = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  const auto w = Analyze(m);
  ASSERT_TRUE(w.whip_hz);
  ASSERT_TRUE(w.sign_change_hz);
  EXPECT_NEAR(*w.sign_change_hz, std::sqrt(x) / kTwoPi, kClosedForm * std::sqrt(x) / kTwoPi);
  EXPECT_LT(*w.whip_hz, *w.sign_change_hz);
}

TEST(MasslessPointMassStator, DiffersFromTheRotorOnlyModelAsThePaperSays) {
  // "Comparing Yu et al. equations of motion with Black's": the massless Black
  // stator deflects under the friction force too, so it needs more friction
  // for a given precession: its band starts higher and ends lower.
  const double ks = 3.361e6;
  const auto black = Analyze(Jeffcott(model::MakePointMassStator(0, ks, 0)));
  const auto yu = Analyze(Jeffcott(model::MakeRotorOnlyStator(ks)));
  ASSERT_EQ(black.bands.size(), 1u);
  ASSERT_EQ(yu.bands.size(), 1u);
  EXPECT_GT(black.bands[0].low_hz, yu.bands[0].low_hz);
  EXPECT_LT(black.bands[0].high_hz, yu.bands[0].high_hz);
  EXPECT_GT(*black.friction_threshold, *yu.friction_threshold);
  // Different by far more than the edges' precision: two models, not one
  // (the stiff stator, k_s = 12 k, makes the lower edges close; the upper
  // edges, where the stator's compliance matters, part by about 1 %).
  EXPECT_GT(black.bands[0].low_hz - yu.bands[0].low_hz, 1e-5 * yu.bands[0].low_hz);
  EXPECT_GT(yu.bands[0].high_hz - black.bands[0].high_hz, 1e-3 * yu.bands[0].high_hz);
}

TEST(ModalStator, OneModeIsThePointMassStatorToRoundOff) {
  const double ms = 139, ks = 3.361e6, cs = 216;
  const double wn = std::sqrt(ks / ms), zeta = cs / (2 * std::sqrt(ks * ms));
  model::ModalStator modal;
  modal.modes = {{wn / kTwoPi, ms, zeta}};
  const auto point = Jeffcott(model::MakePointMassStator(ms, ks, cs)), one_mode = Jeffcott(modal);
  const auto sp = Receptances(point), sm = Receptances(one_mode);
  for (double hz = 0.5; hz < 60; hz *= 1.07) {
    const Complex a = sp.Stator(-kTwoPi * hz), b = sm.Stator(-kTwoPi * hz);
    EXPECT_NEAR(std::abs(a - b), 0, 1e-13 * std::abs(a)) << hz;
  }
  const auto wp = Analyze(point);
  ASSERT_TRUE(wp.whip_hz);
  ExpectSameBands(Analyze(one_mode), wp, 1e-11);
}

TEST(ModalStator, BetaIsTheSumOfItsModes) {
  model::ModalStator modal;
  modal.modes = {{20, 50, 0.02}, {45, 10, 0.0}};  // an undamped mode: a pole the band finder handles
  const auto m = Jeffcott(modal);
  const auto s = Receptances(m);
  for (double hz : {3.0, 19.0, 33.0, 44.0, 60.0}) {
    const double w = kTwoPi * hz;
    Complex expected = 0;
    for (const auto& mode : modal.modes) {
      const double wj = kTwoPi * mode.frequency_hz;
      expected += 1.0 / (mode.modal_mass * Complex(wj * wj - w * w, 2 * mode.damping_ratio * wj * w));
    }
    EXPECT_NEAR(std::abs(s.Stator(w) - expected), 0, 1e-13 * std::abs(expected)) << hz;
  }
  EXPECT_NO_THROW(Analyze(m, 80));
}

TEST(SealStator, BetaIsTheRingOnItsMountAndAJeffcottRotorWhipsNearTheCoupledFrequency) {
  // The whip lies near sqrt((k_r + k_s) / (m_r + m_s)), the rotor and the
  // ring moving together on both springs; with mu = 0.25 the band ends where
  // mu* = mu, 2 % below that undamped frequency.
  const double ms = 60, ks = 2e6, cs = 400;
  const auto m = Jeffcott(model::SealStator{ms, ks, cs});
  const auto s = Receptances(m);
  for (double hz : {1.0, 7.0, 29.0}) {
    const double w = kTwoPi * hz;
    const Complex expected = 1.0 / Complex(ks - ms * w * w, cs * w);
    EXPECT_NEAR(std::abs(s.Stator(w) - expected), 0, 1e-14 * std::abs(expected)) << hz;
  }
  const auto whip = Analyze(m);
  ASSERT_TRUE(whip.whip_hz);
  const auto& r = studyrun::testing::Jeffcott(m.rotor);
  const double coupled_hz = std::sqrt((r.stiffness + ks) / (r.mass + ms)) / kTwoPi;
  EXPECT_LT(*whip.whip_hz, coupled_hz);
  EXPECT_GT(*whip.whip_hz, 0.97 * coupled_hz);
  ExpectSameBands(whip, Analyze(Jeffcott(model::MakePointMassStator(ms, ks, cs))), 1e-14);
}

model::Stator Nested(std::vector<model::StatorLayer> layers) {
  return model::NestedStator{std::move(layers)};
}

TEST(NestedStator, BetaIsTheContactEntryOfTheChainsDynamicCompliance) {
  const auto m = Jeffcott(Nested({{139, 3.361e6, 216}, {400, 8e6, 900}}));
  const auto s = Receptances(m);
  for (double hz : {2.0, 12.0, 25.0, 41.0}) {
    const double w = kTwoPi * hz;
    // [[k1 + j w c1 - m1 w^2, -(k1 + j w c1)], [-(k1 + j w c1), k1 + k2 + j w (c1 + c2) - m2 w^2]] z = [1, 0]
    const Complex s1(3.361e6, w * 216), s2(8e6, w * 900);
    const Complex a11 = s1 - 139 * w * w, a12 = -s1, a22 = s1 + s2 - 400 * w * w;
    const Complex expected = a22 / (a11 * a22 - a12 * a12);
    EXPECT_NEAR(std::abs(s.Stator(w) - expected), 0, 1e-12 * std::abs(expected)) << hz;
  }
}

TEST(NestedStator, ARigidSecondLayerIsThePointMassStator) {
  const double ms = 139, ks = 3.361e6, cs = 216;
  const auto point = Analyze(Jeffcott(model::MakePointMassStator(ms, ks, cs)));
  const auto nested = Analyze(Jeffcott(Nested({{ms, ks, cs}, {1000, 1e9 * ks, 0}})));
  ASSERT_FALSE(point.bands.empty());
  ASSERT_TRUE(point.whip_hz);
  ExpectSameBands(nested, point, 1e-7);  // differences of order k_s / k_2 = 1e-9
}

TEST(NestedStator, AnUndampedChainHasItsPolesHandled) {
  // Without damping beta has poles at the chain's natural frequencies; the
  // rotor's damping still makes bands, found as for a damped chain in the limit.
  const auto undamped = Analyze(Jeffcott(Nested({{139, 3.361e6, 0}, {400, 8e6, 0}})), 60);
  const auto nearly = Analyze(Jeffcott(Nested({{139, 3.361e6, 1e-6}, {400, 8e6, 1e-6}})), 60);
  ExpectSameBands(undamped, nearly, 1e-6);
}

TEST(ContactCompliance, AStiffContactGivesTheRigidAnswer) {
  auto m = testing::SimpleJeffcott();
  m.contact.stiffness = 1e16;
  AnalyticConfig rigid, compliant;
  rigid.max_frequency_hz = compliant.max_frequency_hz = 50;
  compliant.contact_compliance = true;
  const auto a = EvaluateAnalytic(rigid, m), b = EvaluateAnalytic(compliant, m);
  ASSERT_EQ(a.whirl.bands.size(), b.whirl.bands.size());
  EXPECT_NEAR(*b.whirl.whip_hz, *a.whirl.whip_hz, 1e-6 * *a.whirl.whip_hz);
  EXPECT_NEAR(*b.onset_rpm, *a.onset_rpm, 1e-5 * *a.onset_rpm);
  EXPECT_NEAR(b.band_rpm[0].first, a.band_rpm[0].first, 1e-6 * a.band_rpm[0].first);
}

TEST(ContactCompliance, ASoftContactLowersTheWhipAndRaisesTheBandSpeeds) {
  // In series with the stator along the normal the contact softens it: for
  // light damping the whip moves towards sqrt((k + k_s k_L / (k_s + k_L)) / (m + m_s))
  // (the paper's effective stiffness), and rolling at C_r + delta needs a
  // higher speed for the same precession.
  auto m = testing::SimpleJeffcott();
  m.contact.stiffness = 1e7;
  AnalyticConfig rigid, compliant;
  rigid.max_frequency_hz = compliant.max_frequency_hz = 50;
  compliant.contact_compliance = true;
  const auto a = EvaluateAnalytic(rigid, m), b = EvaluateAnalytic(compliant, m);
  ASSERT_TRUE(b.whirl.whip_hz);
  EXPECT_LT(*b.whirl.whip_hz, *a.whirl.whip_hz);
  const double ks = studyrun::testing::PointMass(m.stator).stiffness, kl = m.contact.stiffness, series = ks * kl / (ks + kl);
  const double effective = std::sqrt((studyrun::testing::Jeffcott(m.rotor).stiffness + series) / (studyrun::testing::Jeffcott(m.rotor).mass + studyrun::testing::PointMass(m.stator).mass)) / kTwoPi;
  EXPECT_NEAR(*b.whirl.whip_hz, effective, 0.03 * effective);
  EXPECT_GT(b.band_rpm[0].first, a.band_rpm[0].first);
  // The orbit diverges at the whip edge: rolling there needs an unbounded speed (stored as +inf).
  EXPECT_TRUE(b.whirl.bands[0].diverges);
  EXPECT_TRUE(std::isinf(*b.onset_rpm));
}

// The paper's Jeffcott rotor with a contact of stiffness 1e7 (N/m, or N/m^m)
// under `law`, analysed with the contact's compliance.
AnalyticCaseResult Compliant(model::ContactLaw law, double exponent, model::Stator stator = model::MakePointMassStator(139, 3.361e6, 216)) {
  auto m = Jeffcott(std::move(stator));
  m.contact.stiffness = 1e7;
  m.contact.law = law;
  m.contact.exponent = exponent;
  AnalyticConfig config;
  config.max_frequency_hz = 20;
  config.contact_compliance = true;
  return EvaluateAnalytic(config, m);
}

TEST(ContactCompliance, HuntCrossleyOfExponentOneIsTheLinearLaw) {
  // Issue 19, item 8: the Hunt-Crossley law of exponent 1 gave whip 8.2984 Hz
  // (no amplitude limit) against 7.5292 Hz for the linear law of the same k.
  for (const auto& stator : {model::MakePointMassStator(139, 3.361e6, 216), model::MakeRotorOnlyStator(3.361e6)}) {
    const auto linear = Compliant(model::ContactLaw::kLinear, 1.5, stator);
    const auto hc = Compliant(model::ContactLaw::kHuntCrossley, 1.0, stator);
    ASSERT_TRUE(linear.whirl.whip_hz);
    ASSERT_EQ(hc.whirl.bands.size(), linear.whirl.bands.size());
    for (size_t k = 0; k < linear.whirl.bands.size(); ++k) {
      EXPECT_EQ(hc.whirl.bands[k].low_hz, linear.whirl.bands[k].low_hz);
      EXPECT_EQ(hc.whirl.bands[k].high_hz, linear.whirl.bands[k].high_hz);
      EXPECT_EQ(hc.whirl.bands[k].diverges, linear.whirl.bands[k].diverges);
      EXPECT_EQ(hc.band_rpm[k], linear.band_rpm[k]);
    }
    EXPECT_EQ(hc.whirl.whip_hz, linear.whirl.whip_hz);
    EXPECT_EQ(hc.onset_rpm, linear.onset_rpm);
  }
  EXPECT_NEAR(*Compliant(model::ContactLaw::kHuntCrossley, 1.0).whirl.whip_hz, 7.5292, 1e-4);
}

// Whether C_r + delta(N) = q N has a root, q = |S|^2 / (-Re S), by scanning N
// (no use of the fold's closed form).
bool OrbitByScan(Complex s, double clearance, double k, double exponent) {
  if (!(s.real() < 0)) return false;
  const double q = std::norm(s) / -s.real();
  for (double n = 1e-6; n < 1e30; n *= 1.001)
    if (q * n - clearance - std::pow(n / k, 1 / exponent) >= 0) return true;
  return false;
}

TEST(ContactCompliance, HuntCrossleyBelowExponentOneEndsWhereTheOrbitFolds) {
  // m < 1: the deflection (N/k)^(1/m) outgrows q N, so the orbit exists only
  // while q stays above the fold slope; there it ends with a finite amplitude.
  const double exponent = 0.8, k = 1e7;
  const auto r = Compliant(model::ContactLaw::kHuntCrossley, exponent);
  ASSERT_EQ(r.whirl.bands.size(), 1u);
  const auto& band = r.whirl.bands[0];
  EXPECT_TRUE(band.diverges);
  EXPECT_EQ(r.whirl.whip_hz, band.high_hz);
  const double linear_edge = *Compliant(model::ContactLaw::kLinear, 1.5).whirl.whip_hz;
  const double rigid = 8.2984;
  EXPECT_GT(band.high_hz, linear_edge);
  EXPECT_LT(band.high_hz, rigid);
  auto m = Jeffcott(model::MakePointMassStator(139, 3.361e6, 216));
  const auto s = Receptances(m);
  NormalCompliance normal;
  normal.hc_stiffness = k;
  normal.hc_exponent = exponent;
  normal.clearance = m.contact.clearance;
  const double below = kTwoPi * band.high_hz * (1 - 1e-4), above = kTwoPi * band.high_hz * (1 + 1e-4);
  EXPECT_TRUE(OrbitByScan(s.Backward(below), m.contact.clearance, k, exponent));
  EXPECT_FALSE(OrbitByScan(s.Backward(above), m.contact.clearance, k, exponent));
  const auto n = normal.RollingForce(s.Backward(below));
  ASSERT_TRUE(n);
  EXPECT_FALSE(normal.RollingForce(s.Backward(above)));
  // The onset speed is the fold's finite orbit: the limit of the orbits below
  // it (the force approaches N* as the square root of the distance).
  ASSERT_TRUE(r.onset_rpm && std::isfinite(*r.onset_rpm));
  const auto near = normal.RollingForce(s.Backward(kTwoPi * band.high_hz * (1 - 1e-10)));
  ASSERT_TRUE(near);
  EXPECT_NEAR(*r.onset_rpm, RollingSpeedRpm(band.high_hz, m.contact.clearance + normal.Deflection(*near), m.rotor.radius),
              1e-3 * *r.onset_rpm);
  EXPECT_LT(*n, *near);
}

TEST(ContactCompliance, HuntCrossleyAboveExponentOneKeepsItsOrbitAcrossTheBand) {
  // m > 1: q N outgrows (N/k)^(1/m), so an orbit exists wherever Re S < 0 and
  // nothing diverges: the band is the rigid one; every orbit solves its equation.
  const double exponent = 1.5, k = 1e7;
  const auto r = Compliant(model::ContactLaw::kHuntCrossley, exponent);
  auto m = Jeffcott(model::MakePointMassStator(139, 3.361e6, 216));
  AnalyticConfig rigid_config;
  rigid_config.max_frequency_hz = 20;
  ExpectSameBands(r.whirl, EvaluateAnalytic(rigid_config, m).whirl, 1e-12);
  const auto s = Receptances(m);
  NormalCompliance normal;
  normal.hc_stiffness = k;
  normal.hc_exponent = exponent;
  normal.clearance = m.contact.clearance;
  const auto& band = r.whirl.bands[0];
  for (double x = 0.01; x < 1; x += 0.07) {
    const Complex v = s.Backward(kTwoPi * (band.low_hz + x * (band.high_hz - band.low_hz)));
    const auto n = normal.RollingForce(v);
    ASSERT_TRUE(n) << x;
    EXPECT_NEAR(m.contact.clearance + normal.Deflection(*n), *n * std::norm(v) / -v.real(),
                1e-9 * (m.contact.clearance + normal.Deflection(*n))) << x;
  }
}

TEST(SynchronousRub, ARotorOnlyStatorsSpringDeflectsAlongTheNormalOnly) {
  auto m = testing::ImbalancedJeffcott();
  m.stator = model::MakeRotorOnlyStator(studyrun::testing::PointMass(m.stator).stiffness);
  AnalyticConfig config;
  config.max_frequency_hz = 50;
  config.synchronous_speeds_rpm = {150};
  const auto r = EvaluateAnalytic(config, m);
  ASSERT_FALSE(r.synchronous.empty());
  ASSERT_GT(r.synchronous[0].branch, 0);
  // Eq. (6) with beta = 0 and gamma = 1/k_s: |C_r + N/k_s + alpha (1 + j mu) N| = |alpha m a w^2|.
  const auto s = Receptances(m);
  const double w = 150 * M_PI / 30, n = r.synchronous[0].normal_force_n;
  const Complex lhs = m.contact.clearance + n / m.stator.As<model::RotorOnlyStator>()->stiffness + s.Rotor(w) * Complex(1, m.contact.friction) * n;
  EXPECT_NEAR(std::abs(lhs), std::abs(s.RotorCross(w)) * m.rotor.imbalance * w * w, 1e-9 * std::abs(lhs));
}

}  // namespace
}  // namespace studyrun::analytic
