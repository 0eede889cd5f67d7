#include "engine/analytic/whirl_bands.h"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/model/modal_rotor.h"
#include "tests/analytic/dense_reference.h"
#include "tests/test_support.h"

namespace studyrun::analytic {
namespace {

using studyrun::testing::SimpleJeffcott;
using studyrun::testing::SimpleShaft;

constexpr double kTwoPi = 2 * M_PI;
// Table 1 is quoted to 3-4 digits: the contract asks for 0.5 %.
constexpr double kTable1Tolerance = 0.005;
// Band edges must not depend on the sweep's sampling: 1e-6 relative or better.
constexpr double kEdgeTolerance = 1e-6;

WhirlAnalysis Analyze(const model::Model& m, double max_hz = 50) {
  const Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  return AnalyzeWhirl(s, m.contact.friction, max_hz);
}

// Independent reference: bands of g = Im S + mu Re S <= 0 on a dense uniform
// grid over [lo, hi] Hz.
std::vector<std::pair<double, double>> DenseReference(const Receptance& s, double mu, double lo, double hi, int n) {
  return reference::DenseBands(
      [&](double hz) {
        const auto v = s.Backward(kTwoPi * hz);
        return v.imag() + mu * v.real() <= 0;
      },
      lo, hi, n);
}

TEST(Table1, SimpleShaftWhipFrequenciesMatchThePaper) {
  struct Row {
    double b;
    int modes;
    double whip_hz;
  };
  for (const Row& row : {Row{6.02, 1, 8.29}, Row{6.02, 7, 7.765}, Row{3.01, 1, 6.26}, Row{3.01, 7, 4.76}}) {
    const auto w = Analyze(SimpleShaft(row.modes, row.b));
    ASSERT_TRUE(w.whip_hz) << "b=" << row.b << " n=" << row.modes;
    EXPECT_NEAR(*w.whip_hz, row.whip_hz, kTable1Tolerance * row.whip_hz) << "b=" << row.b << " n=" << row.modes;
  }
}

TEST(Table1, WhipIsTheUpperEdgeOfTheFirstBandJustBelowTheMuStarSignChange) {
  const auto w = Analyze(SimpleShaft(7, 6.02));
  ASSERT_FALSE(w.bands.empty());
  EXPECT_DOUBLE_EQ(*w.whip_hz, w.bands.front().high_hz);
  ASSERT_TRUE(w.sign_change_hz);
  EXPECT_GT(*w.sign_change_hz, *w.whip_hz);
  EXPECT_LT(*w.sign_change_hz, 1.02 * *w.whip_hz);
  // Just below the whip frequency mu* is below mu, just above it is above.
  const Receptance s(model::MakeModalRotor(SimpleShaft(7, 6.02).rotor), SimpleShaft(7, 6.02).stator);
  EXPECT_LT(RequiredFriction(s, *w.whip_hz * (1 - 1e-6)), 0.25);
  EXPECT_GT(RequiredFriction(s, *w.whip_hz * (1 + 1e-6)), 0.25);
}

TEST(Receptance, JeffcottIsBlacksEquation7) {
  const auto m = SimpleJeffcott();
  const Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  for (double w : {1.0, 15.0, 60.0}) {
    const Complex alpha = 1.0 / Complex(studyrun::testing::Jeffcott(m.rotor).stiffness - studyrun::testing::Jeffcott(m.rotor).mass * w * w, studyrun::testing::Jeffcott(m.rotor).damping * w);
    const Complex beta = 1.0 / Complex(studyrun::testing::PointMass(m.stator).stiffness - studyrun::testing::PointMass(m.stator).mass * w * w, studyrun::testing::PointMass(m.stator).damping * w);
    EXPECT_NEAR(std::abs(s.Rotor(w) - alpha), 0, 1e-14 * std::abs(alpha));
    EXPECT_NEAR(std::abs(s.Stator(w) - beta), 0, 1e-14 * std::abs(beta));
  }
}

TEST(Receptance, BeamUsesEquation27WithTheCorrectedDampingTerm) {
  const auto m = SimpleShaft(3, 3.01, 0.02);
  const Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  const auto& b = studyrun::testing::Beam(m.rotor);
  const double rho_a = b.density * model::SectionArea(b);
  const double w = 30.0;
  Complex expected = 0;
  for (int i = 1; i <= 3; ++i) {
    const double wn = std::sqrt(b.youngs_modulus * model::SectionInertia(b) / rho_a) * std::pow(i * M_PI / b.length, 2);
    const double phi2 = 2 / (rho_a * b.length) * std::pow(std::sin(i * M_PI * b.contact_location / b.length), 2);
    expected += phi2 / Complex(-w * w + wn * wn, 2 * 0.02 * wn * w);
  }
  EXPECT_NEAR(std::abs(s.Rotor(w) - expected), 0, 1e-13 * std::abs(expected));
  // Im S > 0 for a backward precession of a damped system.
  EXPECT_GT(s.Backward(w).imag(), 0);
}

TEST(Whip, OneModeBeamAtMidspanIsExactlyTheJeffcottAnswer) {
  const auto beam = SimpleShaft(1, 6.02);
  const auto& b = studyrun::testing::Beam(beam.rotor);
  const double mass = b.density * model::SectionArea(b) * b.length / 2;
  const double w1 = model::MakeModalRotor(beam.rotor).modes[0].natural_frequency;
  model::Model jeffcott = beam;
  jeffcott.rotor.kind = model::JeffcottRotor{mass, mass * w1 * w1, 2 * 0.005 * std::sqrt(mass * mass * w1 * w1)};
  const auto a = Analyze(beam), c = Analyze(jeffcott);
  ASSERT_EQ(a.bands.size(), c.bands.size());
  for (size_t i = 0; i < a.bands.size(); ++i) {
    EXPECT_NEAR(a.bands[i].low_hz, c.bands[i].low_hz, 1e-12 * c.bands[i].low_hz);
    EXPECT_NEAR(a.bands[i].high_hz, c.bands[i].high_hz, 1e-12 * c.bands[i].high_hz);
  }
  EXPECT_NEAR(*a.whip_hz, *c.whip_hz, 1e-12 * *c.whip_hz);
}

TEST(Whip, TendsToThePinnedNaturalFrequencyAsDampingVanishes) {
  auto m = SimpleJeffcott();
  const double kr = studyrun::testing::Jeffcott(m.rotor).stiffness, ks = studyrun::testing::PointMass(m.stator).stiffness, mr = studyrun::testing::Jeffcott(m.rotor).mass, ms = studyrun::testing::PointMass(m.stator).mass;
  const double pinned_hz = std::sqrt((kr + ks) / (mr + ms)) / kTwoPi;
  double previous_error = HUGE_VAL;
  for (double scale : {1.0, 1e-2, 1e-4, 1e-6}) {
    studyrun::testing::Jeffcott(m.rotor).damping = 182 * scale;
    studyrun::testing::PointMass(m.stator).damping = 216 * scale;
    const auto w = Analyze(m);
    ASSERT_TRUE(w.whip_hz) << scale;
    const double error = std::abs(*w.whip_hz - pinned_hz) / pinned_hz;
    EXPECT_LT(error, previous_error) << scale;
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-6);
}

TEST(Whip, UndampedSystemHasNoBandBecauseMuStarIsZero) {
  auto m = SimpleJeffcott();
  studyrun::testing::Jeffcott(m.rotor).damping = 0;
  studyrun::testing::PointMass(m.stator).damping = 0;
  const auto w = Analyze(m);
  EXPECT_TRUE(w.bands.empty());
  EXPECT_FALSE(w.whip_hz);
}

TEST(WhirlBands, QuarterSpanSevenModesHasASecondBandBetweenModes) {
  const auto m = SimpleShaft(7, 3.01);
  const auto modes = model::MakeModalRotor(m.rotor).modes;
  const auto w = Analyze(m);
  ASSERT_GE(w.bands.size(), 2u);
  const double f2 = modes[1].natural_frequency / kTwoPi, f3 = modes[2].natural_frequency / kTwoPi;
  EXPECT_GT(w.bands[1].low_hz, f2);
  EXPECT_LT(w.bands[1].high_hz, f3);
  // The mid-span contact sits on the node of mode 2: no such band there.
  const auto mid = Analyze(SimpleShaft(7, 6.02));
  for (const auto& band : mid.bands) EXPECT_FALSE(band.low_hz > f2 && band.high_hz < f3);
}

TEST(WhirlBands, FrictionBelowTheThresholdGivesNoBandAndNoWhip) {
  auto m = SimpleShaft(7, 3.01);
  const auto w = Analyze(m);
  ASSERT_TRUE(w.friction_threshold);
  m.contact.friction = *w.friction_threshold * 0.999;
  const auto below = Analyze(m);
  for (const auto& band : below.bands) EXPECT_GT(band.low_hz, *w.sign_change_hz);  // only the band above the stator mode
  EXPECT_FALSE(below.whip_hz);
  m.contact.friction = *w.friction_threshold * 1.001;
  const auto above = Analyze(m);
  ASSERT_FALSE(above.bands.empty());
  EXPECT_NEAR(above.bands.front().low_hz, *w.friction_threshold_hz, 0.05 * *w.friction_threshold_hz);
  EXPECT_TRUE(above.whip_hz);
}

TEST(WhirlBands, ZeroFrictionHasNoBand) {
  auto m = SimpleShaft(7, 6.02);
  m.contact.friction = 0;
  EXPECT_TRUE(Analyze(m).bands.empty());
}

TEST(WhirlBands, EdgesDoNotDependOnTheSweepRange) {
  const auto m = SimpleShaft(7, 3.01);
  const auto narrow = Analyze(m, 10.0), wide = Analyze(m, 10000.0);
  ASSERT_FALSE(narrow.bands.empty());
  EXPECT_NEAR(narrow.bands[0].low_hz, wide.bands[0].low_hz, 1e-12 * wide.bands[0].low_hz);
  EXPECT_NEAR(narrow.bands[0].high_hz, wide.bands[0].high_hz, 1e-12 * wide.bands[0].high_hz);
  EXPECT_DOUBLE_EQ(*narrow.whip_hz, *wide.whip_hz);
}

TEST(WhirlBands, OneHertzJeffcottInsideATenKilohertzSweepIsResolved) {
  model::Model m = SimpleJeffcott();
  const double mass = 100, f_rotor = 1.0;
  studyrun::testing::Jeffcott(m.rotor) = {mass, mass * std::pow(kTwoPi * f_rotor, 2), 2 * 0.002 * mass * kTwoPi * f_rotor};
  m.stator = model::MakePointMassStator(20, 20 * std::pow(kTwoPi * 4.0, 2), 2 * 0.01 * 20 * kTwoPi * 4.0);
  const Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  const auto w = AnalyzeWhirl(s, m.contact.friction, 10000.0);
  const auto reference = DenseReference(s, m.contact.friction, 0.5, 5.0, 200000);
  ASSERT_FALSE(reference.empty());
  ASSERT_FALSE(w.bands.empty());
  EXPECT_NEAR(w.bands[0].low_hz, reference[0].first, kEdgeTolerance * reference[0].first);
  EXPECT_NEAR(w.bands[0].high_hz, reference[0].second, kEdgeTolerance * reference[0].second);
}

TEST(WhirlBands, NarrowBandBetweenCloseModesOfATenModeBeamIsFound) {
  // Friction just above the local minimum of mu* between modes 2 and 3 at
  // quarter span: the second band is then a sliver, far narrower than any
  // sampling step, and must still be found with the right edges.
  auto m = SimpleShaft(10, 3.01);
  const Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  const auto modes = model::MakeModalRotor(m.rotor).modes;
  const double f2 = modes[1].natural_frequency / kTwoPi, f3 = modes[2].natural_frequency / kTwoPi;
  double best_mu = HUGE_VAL, best_f = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double f = f2 + (f3 - f2) * i / 200000.0;
    const double mu = RequiredFriction(s, f);
    if (mu > 0 && mu < best_mu) {
      best_mu = mu;
      best_f = f;
    }
  }
  const double mu = best_mu * (1 + 1e-5);
  const auto w = AnalyzeWhirl(s, mu, 50.0);
  const auto reference = DenseReference(s, mu, best_f * 0.995, best_f * 1.005, 400000);
  ASSERT_EQ(reference.size(), 1u);
  ASSERT_LT(reference[0].second - reference[0].first, 1e-3 * best_f) << "the band must be narrow";
  const WhirlBand* found = nullptr;
  for (const auto& band : w.bands)
    if (band.low_hz > f2 && band.high_hz < f3) found = &band;
  ASSERT_NE(found, nullptr);
  EXPECT_NEAR(found->low_hz, reference[0].first, kEdgeTolerance * reference[0].first);
  EXPECT_NEAR(found->high_hz, reference[0].second, kEdgeTolerance * reference[0].second);
}

TEST(Speeds, RollingWithoutSlipMapsPrecessionToRunningSpeed) {
  // r / C_r = 2 for the simple shaft: a 7.765 Hz whip needs 3.88 Hz = 233 rpm.
  EXPECT_NEAR(RollingSpeedRpm(7.765, 0.04445, 0.0889), 7.765 * 60 / 2, 1e-12);
}

}  // namespace
}  // namespace studyrun::analytic
