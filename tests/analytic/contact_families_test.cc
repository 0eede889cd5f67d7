// The analytic analysis of several contacts (issue 22, contact_families.h):
// the receptance matrix against closed forms, the in-phase and anti-phase
// families of Childs & Kumar against the one-contact analysis of the
// symmetric and antisymmetric receptances, against an independent dense
// scan of every contact's Eq. (12), and each contact's single analysis
// against today's one-contact path.
#include "engine/analytic/contact_families.h"

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/analytic/receptance_matrix.h"
#include "engine/common/units.h"
#include "engine/model/modal_rotor.h"
#include "engine/model/model.h"
#include "engine/study/plan.h"
#include "engine/study/study_reader.h"
#include "tests/analytic/dense_reference.h"

namespace studyrun::analytic {
namespace {

constexpr double kRelative = 1e-9;

// The paper's contact and stator (simple shaft: C_r = 0.04445 m, r = 0.0889 m, mu = 0.25).
constexpr const char* kPaperContact =
    "radius: 0.0889, clearance: 0.04445, friction: 0.25, stator: {mass: 139, stiffness: 3.361e6, damping: 216}";

// The paper's simple shaft (12.04 m, 7 modes) with two contacts, the first
// the paper's, the second's keys after its location `second`.
std::string TwoContacts(double b1, double b2, const std::string& second = kPaperContact) {
  return "study: c\nmodel:\n  rotor: {type: uniform_beam, length: 12.04, diameter: 0.1778, density: 7833, "
         "youngs_modulus: 2.068e11, modes: 7, damping_ratio: 0.005}\n"
         "  contacts:\n    - {location: " + fmt::format("{}", b1) + ", " + kPaperContact + "}\n"
         "    - {location: " + fmt::format("{}", b2) + ", " + second + "}\n"
         "analyses:\n  analytic: {max_frequency_hz: 50}\n";
}

struct Case {
  study::Study study;
  model::Model model;
  model::ModalRotor rotor;
};

Case Build(const std::string& text) {
  Case c{study::ParseStudy(text, "c.yaml"), {}, {}};
  const study::Plan plan(c.study);
  c.model = model::BuildModel(plan.Case(0).model);
  c.rotor = model::MakeModalRotor(c.model.rotor);
  return c;
}

const ContactFamily* Family(const ContactFamilies& f, const std::string& name) {
  for (const auto& x : f.families)
    if (x.name == name) return &x;
  return nullptr;
}

// Contact 1's modal rotor with Phi_i^2 replaced by Phi_i(b1) (Phi_i(b1) + sign Phi_i(b2)):
// its Receptance is alpha_11 + sign alpha_12 + beta (needs every product >= 0,
// as for b2 = L - b1 on a pinned-pinned beam: 2 Phi^2 or 0 per mode).
Receptance Combined(const model::ModalRotor& rotor, const model::Stator& stator, double sign, double kappa) {
  model::ModalRotor one = model::AtContact(rotor, 0);
  double scale = 0;  // the shapes' size: a product that should be 0 is rounding below it
  for (size_t i = 0; i < one.modes.size(); ++i) scale = std::max(scale, std::pow(rotor.ShapeAt(0, i), 2));
  for (size_t i = 0; i < one.modes.size(); ++i) {
    const double p = rotor.ShapeAt(0, i) * (rotor.ShapeAt(0, i) + sign * rotor.ShapeAt(1, i));
    EXPECT_GT(p, -1e-12 * scale) << "mode " << i + 1;
    one.modes[i].shape_at_contact = std::sqrt(std::max(p, 0.0));
  }
  return Receptance(one, stator, kappa);
}

void ExpectSameBands(const std::vector<WhirlBand>& a, const std::vector<WhirlBand>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k].low_hz, b[k].low_hz, kRelative * b[k].low_hz) << "band " << k + 1;
    EXPECT_NEAR(a[k].high_hz, b[k].high_hz, kRelative * b[k].high_hz) << "band " << k + 1;
    EXPECT_EQ(a[k].clipped, b[k].clipped);
  }
}

TEST(ReceptanceMatrix, BeamEntriesAreTheClosedFormSums) {
  const Case c = Build(TwoContacts(3.01, 7.5));
  const auto sites = model::ContactSites(c.model);
  const ReceptanceMatrix s(c.rotor, {sites[0].stator, sites[1].stator}, 0.5);
  // Eq. (20): Phi_i(z) = sqrt(2 / (rho A L)) sin(i pi z / L), omega_i = (i pi / L)^2 sqrt(EI / rho A).
  const double L = 12.04, d = 0.1778, rho_a = 7833 * M_PI * d * d / 4, ei = 2.068e11 * M_PI * std::pow(d, 4) / 64;
  for (double hz : {0.7, 2.3, 5.1, 17.0}) {
    const double omega = kTwoPi * hz;
    Complex a11 = 0, a12 = 0;
    for (int i = 1; i <= 7; ++i) {
      const double k = i * M_PI / L, wi = k * k * std::sqrt(ei / rho_a), amp = std::sqrt(2 / (rho_a * L));
      const Complex den(wi * wi - omega * omega, -2 * 0.005 * wi * omega);
      a11 += amp * std::sin(k * 3.01) * amp * std::sin(k * 3.01) / den;
      a12 += amp * std::sin(k * 3.01) * amp * std::sin(k * 7.5) / den;
    }
    const Complex beta = 1.0 / Complex(3.361e6 - 139 * omega * omega, -216 * omega);  // Eq. (7) at w = -Omega
    const Eigen::MatrixXcd m = s.Backward(omega);
    EXPECT_LT(std::abs(m(0, 0) - (a11 + beta)), 1e-9 * std::abs(a11 + beta)) << hz;
    EXPECT_LT(std::abs(m(0, 1) - a12), 1e-9 * std::abs(a12)) << hz;
    EXPECT_EQ(m(0, 1), m(1, 0));
  }
}

TEST(ReceptanceMatrix, CoupledRotorDiagonalIsEachContactsOwnReceptance) {
  // A finite-element rotor with gyroscopic moments and damped bearings: the
  // full modal solve at the rolling spin kappa Omega, contact by contact.
  const std::string text =
      "study: c\nmodel:\n  rotor:\n    type: finite_element\n    material: {density: 7810, youngs_modulus: 2.11e11, poisson_ratio: 0.3}\n"
      "    sections: [{length: 0.56, diameter: 0.01, elements: 14}]\n"
      "    disks: [{location: 0.28, mass: 0.8, polar_inertia: 6.5e-4, diametral_inertia: 3.5e-4}]\n"
      "    bearings: [{location: 0.0, stiffness: 1.0e6, damping: 40}, {location: 0.56, stiffness: 2.0e6, damping: 10}]\n"
      "    modes: 4\n    damping_ratio: 0.01\n    gyroscopic: true\n"
      "  contacts:\n"
      "    - {location: 0.2, radius: 0.005, clearance: 2.0e-4, friction: 0.2, stator: {mass: 1.0, stiffness: 1.0e5, damping: 20}}\n"
      "    - {location: 0.45, radius: 0.005, clearance: 2.0e-4, friction: 0.2, stator: {mass: 0.5, stiffness: 3.0e5, damping: 5}}\n"
      "analyses:\n  analytic: {max_frequency_hz: 100}\n";
  const Case c = Build(text);
  ASSERT_FALSE(c.rotor.Uncoupled());
  const auto sites = model::ContactSites(c.model);
  const double kappa = 2.0e-4 / 0.005;
  const ReceptanceMatrix s(c.rotor, {sites[0].stator, sites[1].stator}, kappa);
  for (double hz : {3.0, 11.0, 40.0, 90.0}) {
    const Eigen::MatrixXcd m = s.Backward(kTwoPi * hz);
    for (size_t k = 0; k < 2; ++k) {
      const Receptance one(model::AtContact(c.rotor, k), sites[k].stator, kappa);
      const Complex own = one.Backward(kTwoPi * hz);
      const auto kk = static_cast<Eigen::Index>(k);
      EXPECT_LT(std::abs(m(kk, kk) - own), 1e-9 * std::abs(own)) << hz << " contact " << k + 1;
    }
    EXPECT_LT(std::abs(m(0, 1) - m(1, 0)), 1e-12 * std::abs(m(0, 1)));
  }
}

TEST(ContactFamilies, SymmetricInPhaseIsTheSymmetricReceptance) {
  const Case c = Build(TwoContacts(3.01, 12.04 - 3.01));
  const ContactFamilies f = EvaluateContactFamilies(*c.study.analytic, c.model, c.rotor);
  ASSERT_TRUE(f.simultaneous);
  EXPECT_EQ(f.reason, "");
  const ContactFamily* in = Family(f, "in_phase");
  ASSERT_NE(in, nullptr);
  const auto sites = model::ContactSites(c.model);
  const double kappa = 0.04445 / 0.0889;
  const Receptance sym = Combined(c.rotor, sites[0].stator, +1, kappa);
  const WhirlAnalysis expected = AnalyzeWhirl(sym, 0.25, 50);
  ASSERT_FALSE(expected.bands.empty());
  ExpectSameBands(in->bands, expected.bands);
  ASSERT_TRUE(expected.whip_hz);
  ASSERT_TRUE(in->whip_hz);
  EXPECT_NEAR(*in->whip_hz, *expected.whip_hz, kRelative * *expected.whip_hz);
  EXPECT_NEAR(*in->sign_change_hz, *expected.sign_change_hz, kRelative * *expected.sign_change_hz);
  // Its onset from rolling kinematics, omega = Omega C_r / r.
  EXPECT_DOUBLE_EQ(*in->onset_rpm, *in->whip_hz * 60 * 0.04445 / 0.0889);
  // Pointwise: each contact's S^eff is alpha_11 + alpha_12 + beta.
  const ReceptanceMatrix s(c.rotor, {sites[0].stator, sites[1].stator}, kappa);
  for (double hz : {1.0, 3.3, 4.0, 9.0, 23.0}) {
    const auto eff = EffectiveReceptances(s, {0.04445, 0.04445}, kTwoPi * hz);
    const Complex want = sym.Backward(kTwoPi * hz);
    for (const Complex& x : eff) EXPECT_LT(std::abs(x - want), 1e-9 * std::abs(want)) << hz;
  }
}

TEST(ContactFamilies, SymmetricAntiPhaseIsTheAntisymmetricReceptance) {
  const Case c = Build(TwoContacts(3.01, 12.04 - 3.01));
  const ContactFamilies f = EvaluateContactFamilies(*c.study.analytic, c.model, c.rotor);
  const ContactFamily* anti = Family(f, "anti_phase");
  ASSERT_NE(anti, nullptr);
  const auto sites = model::ContactSites(c.model);
  const Receptance antisym = Combined(c.rotor, sites[0].stator, -1, 0.5);
  const WhirlAnalysis expected = AnalyzeWhirl(antisym, 0.25, 50);
  ASSERT_FALSE(expected.bands.empty());
  ExpectSameBands(anti->bands, expected.bands);
  ASSERT_EQ(anti->whip_hz.has_value(), expected.whip_hz.has_value());
  if (expected.whip_hz) {
    EXPECT_NEAR(*anti->whip_hz, *expected.whip_hz, kRelative * *expected.whip_hz);
  }
  // The anti-phase family lives on the even (antisymmetric) modes: its whip
  // lies above the in-phase one's.
  ASSERT_TRUE(Family(f, "in_phase")->whip_hz && anti->whip_hz);
  EXPECT_GT(*anti->whip_hz, *Family(f, "in_phase")->whip_hz);
}

TEST(ContactFamilies, CurvesAreTheReceptanceMatrixAndEachContactsEffectiveReceptance) {
  std::string text = TwoContacts(3.01, 12.04 - 3.01);
  text.replace(text.find("{max_frequency_hz: 50}"), 22, "{max_frequency_hz: 50, curve_points: 5}");
  const Case c = Build(text);
  const ContactFamilies f = EvaluateContactFamilies(*c.study.analytic, c.model, c.rotor);
  const auto sites = model::ContactSites(c.model);
  const ReceptanceMatrix s(c.rotor, {sites[0].stator, sites[1].stator}, 0.5);
  ASSERT_EQ(f.receptance.size(), 15u);  // 5 frequencies x (1,1), (1,2), (2,2)
  for (const auto& p : f.receptance) {
    EXPECT_DOUBLE_EQ(p.frequency_hz, 10.0 * p.i);
    EXPECT_LE(p.k, p.l);
    EXPECT_EQ(p.s, s.Backward(kTwoPi * p.frequency_hz)(static_cast<Eigen::Index>(p.k - 1), static_cast<Eigen::Index>(p.l - 1)));
  }
  // In phase, each contact's curve is the symmetric receptance's mu*.
  const Receptance sym = Combined(c.rotor, sites[0].stator, +1, 0.5);
  const ContactFamily* in = Family(f, "in_phase");
  ASSERT_EQ(in->curve.size(), 10u);
  for (const auto& p : in->curve) {
    const Complex want = sym.Backward(kTwoPi * p.point.frequency_hz);
    EXPECT_NEAR(p.point.mu_required, -want.imag() / want.real(), 1e-9 * std::abs(want.imag() / want.real()));
  }
  EXPECT_EQ(in->curve.front().contact, 1u);
  EXPECT_EQ(in->curve.back().contact, 2u);
  // single_2's is its own analysis' friction curve.
  const AnalyticCaseResult two = EvaluateSingleContact(*c.study.analytic, c.model, c.rotor, 1);
  const ContactFamily* single = Family(f, "single_2");
  ASSERT_EQ(single->curve.size(), two.curve.size());
  for (size_t i = 0; i < two.curve.size(); ++i) {
    EXPECT_EQ(single->curve[i].contact, 2u);
    EXPECT_EQ(single->curve[i].point.re_s, two.curve[i].re_s);
  }
}

TEST(ContactFamilies, AsymmetricBandsAreWhereEveryContactRollsOnADenseScan) {
  // Two unlike contacts (the second's stator softer, its friction lower):
  // no symmetry to lean on. The reference scans Eq. (12) for every contact's
  // S^eff (from F = S^{-1} e, no pole-free form) on a dense grid.
  const Case c = Build(TwoContacts(3.01, 7.6, "radius: 0.0889, clearance: 0.04445, friction: 0.15, stator: {mass: 60, stiffness: 1.5e6, damping: 300}"));
  const ContactFamilies f = EvaluateContactFamilies(*c.study.analytic, c.model, c.rotor);
  const auto sites = model::ContactSites(c.model);
  const ReceptanceMatrix s(c.rotor, {sites[0].stator, sites[1].stator}, 0.5);
  const double mu[] = {0.25, 0.15};
  int bands = 0;
  for (const char* name : {"in_phase", "anti_phase"}) {
    const ContactFamily* fam = Family(f, name);
    ASSERT_NE(fam, nullptr);
    const auto signs = FamilySigns(name, 2);
    const std::vector<double> e = {signs[0] * 0.04445, signs[1] * 0.04445};
    auto rolls = [&](double hz) {
      const auto eff = EffectiveReceptances(s, e, kTwoPi * hz);
      for (size_t k = 0; k < 2; ++k) {
        const double m = -eff[k].imag() / eff[k].real();
        if (!(eff[k].real() < 0 && m >= 0 && m <= mu[k])) return false;
      }
      return true;
    };
    const auto dense = reference::DenseBands(rolls, 0.05, 50, 200000);
    ASSERT_EQ(fam->bands.size(), dense.size()) << name;
    for (size_t k = 0; k < dense.size(); ++k) {
      EXPECT_NEAR(fam->bands[k].low_hz, dense[k].first, 1e-9 * dense[k].first) << name << " band " << k + 1;
      EXPECT_NEAR(fam->bands[k].high_hz, dense[k].second, 1e-9 * dense[k].second) << name << " band " << k + 1;
    }
    bands += static_cast<int>(dense.size());
  }
  EXPECT_GT(bands, 0);
}

TEST(ContactFamilies, AnUndampedRotorsPolesNeitherHideNorAddBands) {
  // zeta = 0: the rotor's modes are true poles of S (only the stators damp).
  // In phase on the symmetric pair S^eff jumps through infinity at the odd
  // modes and stays finite at the even ones (the forces do not excite them);
  // the bordered form (ReceptanceMatrix::Bordered) must give the symmetric
  // receptance's bands, and on an asymmetric pair the dense scan's. An edge
  // on a pole, where S^eff's phase is of the order of the distance to it,
  // holds to 1e-7 (the determinants' rounding), every other to 1e-9; a band
  // narrower than the scan's step may start at a pole seen by one contact
  // only (its S^eff there jumps from -inf as one contact's does).
  auto undamped = [](std::string text) {
    text.replace(text.find("damping_ratio: 0.005"), 20, "damping_ratio: 0");
    return text;
  };
  const Case sym = Build(undamped(TwoContacts(3.01, 12.04 - 3.01)));
  auto at_pole = [&](double hz) {
    for (const auto& mode : sym.rotor.modes)
      if (std::abs(hz - mode.natural_frequency / kTwoPi) <= 1e-7 * hz) return true;
    return false;
  };
  auto near = [&](double got, double want, const std::string& what) {
    EXPECT_NEAR(got, want, (at_pole(want) ? 1e-7 : kRelative) * want) << what;
  };
  {
    const ContactFamilies f = EvaluateContactFamilies(*sym.study.analytic, sym.model, sym.rotor);
    const auto sites = model::ContactSites(sym.model);
    for (double sign : {+1.0, -1.0}) {
      const WhirlAnalysis expected = AnalyzeWhirl(Combined(sym.rotor, sites[0].stator, sign, 0.5), 0.25, 50);
      const ContactFamily* fam = Family(f, sign > 0 ? "in_phase" : "anti_phase");
      ASSERT_FALSE(expected.bands.empty());
      ASSERT_EQ(fam->bands.size(), expected.bands.size()) << fam->name;
      for (size_t k = 0; k < expected.bands.size(); ++k) {
        near(fam->bands[k].low_hz, expected.bands[k].low_hz, fam->name + " low");
        near(fam->bands[k].high_hz, expected.bands[k].high_hz, fam->name + " high");
      }
      ASSERT_EQ(fam->whip_hz.has_value(), expected.whip_hz.has_value());
      if (expected.whip_hz) {
        near(*fam->whip_hz, *expected.whip_hz, fam->name + " whip");
      }
    }
  }
  const Case c = Build(undamped(TwoContacts(3.01, 7.6)));
  const ContactFamilies f = EvaluateContactFamilies(*c.study.analytic, c.model, c.rotor);
  const auto sites = model::ContactSites(c.model);
  const ReceptanceMatrix s(c.rotor, {sites[0].stator, sites[1].stator}, 0.5);
  constexpr int kSteps = 200000;
  constexpr double kStep = (50 - 0.05) / kSteps;
  for (const char* name : {"in_phase", "anti_phase"}) {
    const auto signs = FamilySigns(name, 2);
    const std::vector<double> e = {signs[0] * 0.04445, signs[1] * 0.04445};
    auto rolls = [&](double hz) {
      for (const Complex& x : EffectiveReceptances(s, e, kTwoPi * hz)) {
        const double m = -x.imag() / x.real();
        if (!(x.real() < 0 && m >= 0 && m <= 0.25)) return false;
      }
      return true;
    };
    const auto dense = reference::DenseBands(rolls, 0.05, 50, kSteps);
    std::vector<WhirlBand> wide;
    for (const auto& band : Family(f, name)->bands) {
      if (band.high_hz - band.low_hz > kStep)
        wide.push_back(band);
      else
        EXPECT_TRUE(at_pole(band.low_hz)) << name << " narrow band at " << band.low_hz;
    }
    ASSERT_EQ(wide.size(), dense.size()) << name;
    for (size_t k = 0; k < dense.size(); ++k) {
      near(wide[k].low_hz, dense[k].first, std::string(name) + " low");
      near(wide[k].high_hz, dense[k].second, std::string(name) + " high");
    }
  }
}

TEST(ContactFamilies, UnequalRadiusToClearanceHasNoSimultaneousRolling) {
  const Case c = Build(TwoContacts(3.01, 7.6, "radius: 0.0889, clearance: 0.03, friction: 0.25, stator: {mass: 139, stiffness: 3.361e6, damping: 216}"));
  const ContactFamilies f = EvaluateContactFamilies(*c.study.analytic, c.model, c.rotor);
  EXPECT_FALSE(f.simultaneous);
  EXPECT_EQ(f.reason, kUnequalRatio);
  EXPECT_NEAR(f.ratio_spread, 0.04445 / 0.03 - 1, 1e-12);
  EXPECT_EQ(Family(f, "in_phase"), nullptr);
  EXPECT_EQ(Family(f, "anti_phase"), nullptr);
  ASSERT_NE(Family(f, "single_2"), nullptr);
  EXPECT_EQ(f.families.size(), 1u);  // single_1 is the case's own analytic result
}

TEST(ContactFamilies, EachSingleIsTheOneContactAnalysisBitForBit) {
  const Case c = Build(TwoContacts(3.01, 7.6, "radius: 0.0889, clearance: 0.04445, friction: 0.3, stator: {mass: 60, stiffness: 1.5e6, damping: 300}"));
  const AnalyticConfig config = *c.study.analytic;
  // single_1: the case's analytic result (EvaluateAnalytic on the several-contact model).
  const AnalyticCaseResult top = EvaluateAnalytic(config, c.model, c.rotor);
  const AnalyticCaseResult one = EvaluateSingleContact(config, c.model, c.rotor, 0);
  ASSERT_EQ(top.whirl.bands.size(), one.whirl.bands.size());
  for (size_t k = 0; k < one.whirl.bands.size(); ++k) {
    EXPECT_EQ(top.whirl.bands[k].low_hz, one.whirl.bands[k].low_hz);
    EXPECT_EQ(top.whirl.bands[k].high_hz, one.whirl.bands[k].high_hz);
  }
  EXPECT_EQ(top.whirl.whip_hz, one.whirl.whip_hz);
  // single_2: the one-contact model whose shorthand is contact 2, run as today.
  const std::string shorthand =
      "study: c\nmodel:\n  rotor: {type: uniform_beam, length: 12.04, diameter: 0.1778, density: 7833, "
      "youngs_modulus: 2.068e11, modes: 7, damping_ratio: 0.005, contact_location: 7.6, radius: 0.0889}\n"
      "  stator: {mass: 60, stiffness: 1.5e6, damping: 300}\n  contact: {clearance: 0.04445, friction: 0.3}\n"
      "analyses:\n  analytic: {max_frequency_hz: 50}\n";
  const Case s = Build(shorthand);
  const AnalyticCaseResult today = EvaluateAnalytic(config, s.model, s.rotor);
  const ContactFamilies f = EvaluateContactFamilies(config, c.model, c.rotor);
  const ContactFamily* two = Family(f, "single_2");
  ASSERT_NE(two, nullptr);
  ASSERT_FALSE(today.whirl.bands.empty());
  ASSERT_EQ(two->bands.size(), today.whirl.bands.size());
  for (size_t k = 0; k < two->bands.size(); ++k) {
    EXPECT_EQ(two->bands[k].low_hz, today.whirl.bands[k].low_hz);
    EXPECT_EQ(two->bands[k].high_hz, today.whirl.bands[k].high_hz);
    EXPECT_EQ(two->band_rpm[k], today.band_rpm[k]);
  }
  EXPECT_EQ(two->whip_hz, today.whirl.whip_hz);
  EXPECT_EQ(two->onset_rpm, today.onset_rpm);
  // The two contacts see different rotors: their whips differ.
  ASSERT_TRUE(two->whip_hz && top.whirl.whip_hz);
  EXPECT_NE(*two->whip_hz, *top.whirl.whip_hz);
}

TEST(ContactFamilies, AnyContactsStatorAndTheDerivedSweep) {
  // Without a study sweep end each single derives its own, and the
  // simultaneous families take the highest.
  std::string text = TwoContacts(3.01, 12.04 - 3.01, "radius: 0.0889, clearance: 0.04445, friction: 0.25, stator: {mass: 20, stiffness: 9.0e6, damping: 300}");
  text.replace(text.find("{max_frequency_hz: 50}"), 22, "{}");
  const Case c = Build(text);
  const ContactFamilies f = EvaluateContactFamilies(*c.study.analytic, c.model, c.rotor);
  const auto sites = model::ContactSites(c.model);
  const double own1 = DerivedMaxFrequencyHz(model::AtContact(c.rotor, 0), sites[0].stator);
  const double own2 = DerivedMaxFrequencyHz(model::AtContact(c.rotor, 1), sites[1].stator);
  EXPECT_EQ(Family(f, "single_2")->max_frequency_hz, own2);
  EXPECT_EQ(Family(f, "in_phase")->max_frequency_hz, std::max(own1, own2));
  EXPECT_EQ(Family(f, "anti_phase")->max_frequency_hz, std::max(own1, own2));
}

}  // namespace
}  // namespace studyrun::analytic
