// Band finding for every split of damping between rotor and stator (issue 8):
// an undamped side puts a true pole in S, which the band finder must handle
// without a solver exception and with the edges of a dense reference; and
// the bands below a frequency must not depend on where the sweep ends.
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/analytic/whirl_bands.h"
#include "engine/model/modal_rotor.h"
#include "tests/analytic/dense_reference.h"
#include "tests/test_support.h"

namespace studyrun::analytic {
namespace {

constexpr double kTwoPi = 2 * M_PI;

// Eq. (12) tested directly on a dense uniform grid over (lo, hi] Hz: Re S < 0
// and 0 < mu* <= mu. An edge at a pole (where mu* jumps) is bisected like any other.
std::vector<std::pair<double, double>> DenseBands(const Receptance& s, double mu, double lo, double hi, int n) {
  return reference::DenseBands(
      [&](double hz) {
        const auto v = s.Backward(kTwoPi * hz);
        const double mu_star = -v.imag() / v.real();
        return v.real() < 0 && mu_star > 0 && mu_star <= mu;
      },
      lo, hi, n);
}

struct Split {
  bool beam;            // 7-mode simple shaft at L/4, else Black's Jeffcott rotor
  bool rotor_damped;
  bool stator_massive;  // 139 kg, else massless
  bool stator_damped;
};

std::string Name(const ::testing::TestParamInfo<Split>& info) {
  const Split& s = info.param;
  return fmt::format("{}_rotor{}_{}stator{}", s.beam ? "beam" : "jeffcott", s.rotor_damped ? "Damped" : "Undamped",
                     s.stator_massive ? "massive" : "massless", s.stator_damped ? "Damped" : "Undamped");
}

model::Model ModelOf(const Split& split) {
  model::Model m = split.beam ? testing::SimpleShaft(7, 3.01, split.rotor_damped ? 0.005 : 0.0) : testing::SimpleJeffcott();
  if (!split.beam && !split.rotor_damped) studyrun::testing::Jeffcott(m.rotor).damping = 0;
  if (!split.stator_massive) studyrun::testing::PointMass(m.stator).mass = 0;
  if (!split.stator_damped) studyrun::testing::PointMass(m.stator).damping = 0;
  return m;
}

class DampingSplit : public ::testing::TestWithParam<Split> {};

TEST_P(DampingSplit, BandsMatchADenseReferenceOfEquation12) {
  const model::Model m = ModelOf(GetParam());
  const Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  WhirlAnalysis w;
  ASSERT_NO_THROW(w = AnalyzeWhirl(s, m.contact.friction, 50.0));
  if (!GetParam().rotor_damped && !GetParam().stator_damped) {
    EXPECT_TRUE(w.bands.empty()) << "undamped: mu* = 0 everywhere, Eq. (12) asks 0 < mu*";
    return;
  }
  const auto reference = DenseBands(s, m.contact.friction, 1e-3, 50.0, 400000);
  ASSERT_FALSE(reference.empty());
  std::vector<std::pair<double, double>> found;
  for (const auto& b : w.bands)
    if (!b.clipped) found.push_back({b.low_hz, b.high_hz});
  std::vector<std::pair<double, double>> expected;
  for (const auto& b : reference)
    if (b.second < 50.0 * (1 - 1e-9)) expected.push_back(b);
  ASSERT_EQ(found.size(), expected.size());
  for (size_t k = 0; k < found.size(); ++k) {
    EXPECT_NEAR(found[k].first, expected[k].first, 1e-7 * expected[k].first) << "band " << k + 1;
    EXPECT_NEAR(found[k].second, expected[k].second, 1e-7 * expected[k].second) << "band " << k + 1;
  }
  // The whip, when there is one, is a band edge below the mu* sign change.
  if (w.whip_hz) {
    ASSERT_TRUE(w.sign_change_hz);
    EXPECT_LE(*w.whip_hz, *w.sign_change_hz);
  }
}

INSTANTIATE_TEST_SUITE_P(All, DampingSplit,
                         ::testing::Values(Split{false, false, true, true}, Split{false, true, true, false},
                                           Split{false, false, false, true}, Split{false, true, false, false},
                                           Split{false, false, true, false}, Split{false, true, true, true},
                                           Split{true, false, true, true}, Split{true, true, true, false},
                                           Split{true, false, false, true}, Split{true, true, false, false},
                                           Split{true, false, true, false}, Split{true, true, true, true}),
                         Name);

TEST(PoleFreeReceptance, KeepsTheSignsAndMuStarOfSAndIsFiniteAtThePoles) {
  model::Model m = testing::SimpleShaft(7, 3.01, 0.0);  // every mode undamped
  studyrun::testing::PointMass(m.stator).damping = 0;
  studyrun::testing::PointMass(m.stator).mass = 139;
  studyrun::testing::Beam(m.rotor).damping_ratio[2] = 0.01;  // one damped mode keeps Im S > 0
  const auto rotor = model::MakeModalRotor(m.rotor);
  const Receptance s(rotor, m.stator);
  for (double hz = 0.05; hz < 60; hz *= 1.07) {
    const Complex a = s.Backward(kTwoPi * hz), b = s.BackwardPoleFree(kTwoPi * hz);
    EXPECT_EQ(a.real() < 0, b.real() < 0) << hz;
    EXPECT_NEAR(-a.imag() / a.real(), -b.imag() / b.real(), 1e-9 * std::abs(a.imag() / a.real())) << hz;
  }
  for (const auto& mode : rotor.modes) {
    const Complex v = s.BackwardPoleFree(mode.natural_frequency);
    EXPECT_TRUE(std::isfinite(v.real()) && std::isfinite(v.imag())) << mode.natural_frequency;
  }
  const Complex at_stator = s.BackwardPoleFree(std::sqrt(studyrun::testing::PointMass(m.stator).stiffness / studyrun::testing::PointMass(m.stator).mass));
  EXPECT_TRUE(std::isfinite(at_stator.real()));
}

TEST(PoleFreeReceptance, IsBackwardItselfWithoutAnUndampedPole) {
  const auto m = testing::SimpleShaft(7, 3.01);
  const Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  for (double w : {0.3, 7.0, 45.0, 300.0}) EXPECT_EQ(s.Backward(w), s.BackwardPoleFree(w));
}

TEST(WideSweep, BandsBelowFiftyHertzDoNotDependOnWhereTheSweepEnds) {
  for (double b : {6.02, 3.01}) {
    const auto m = testing::SimpleShaft(7, b);
    const Receptance s(model::MakeModalRotor(m.rotor), m.stator);
    const auto reference = AnalyzeWhirl(s, m.contact.friction, 50.0);
    ASSERT_TRUE(reference.whip_hz);
    for (double top : {1e3, 1e6, 1e9, 1e15}) {
      const auto wide = AnalyzeWhirl(s, m.contact.friction, top);
      ASSERT_TRUE(wide.whip_hz) << "b=" << b << " top=" << top;
      EXPECT_NEAR(*wide.whip_hz, *reference.whip_hz, 1e-12 * *reference.whip_hz) << top;
      for (const auto& band : reference.bands) {
        if (band.clipped) continue;
        bool matched = false;
        for (const auto& other : wide.bands)
          matched = matched || (std::abs(other.low_hz - band.low_hz) <= 1e-12 * band.low_hz &&
                                std::abs(other.high_hz - band.high_hz) <= 1e-12 * band.high_hz);
        EXPECT_TRUE(matched) << "b=" << b << " top=" << top << " band " << band.low_hz << "-" << band.high_hz;
      }
    }
  }
}

}  // namespace
}  // namespace studyrun::analytic

namespace studyrun::analytic {
namespace {

TEST(PoleFreeReceptance, TheBatchEvaluationIsTheOneAtATimeEvaluationBitForBit) {
  model::Model undamped = testing::SimpleShaft(7, 3.01, 0.0);  // poles: the scalar path inside
  for (const model::Model& m : {testing::SimpleShaft(7, 3.01), testing::SimpleJeffcott(), undamped}) {
    const Receptance s(model::MakeModalRotor(m.rotor), m.stator);
    std::vector<double> w, re(1001), im(1001);
    for (int i = 0; i < 1001; ++i) w.push_back(0.01 * std::pow(1.013, i));
    s.BackwardPoleFree(w.data(), w.size(), re.data(), im.data());
    for (size_t i = 0; i < w.size(); ++i) {
      const Complex one = s.BackwardPoleFree(w[i]);
      ASSERT_EQ(re[i], one.real()) << w[i];
      ASSERT_EQ(im[i], one.imag()) << w[i];
    }
  }
}

}  // namespace
}  // namespace studyrun::analytic
