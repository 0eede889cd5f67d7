// The transient with every contact active (issue 22): two identical contacts
// placed symmetrically on the pinned-pinned simple shaft stay in phase and whip
// at the whip frequency of the symmetric receptance alpha_11 + alpha_12 + beta;
// contacts with different r / C_r run and are each classified; the events of
// every contact are located; the run's regime follows the severity rule.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "engine/analytic/receptance.h"
#include "engine/analytic/whirl_bands.h"
#include "engine/common/units.h"
#include "engine/transient/dormand_prince.h"
#include "engine/transient/simulate.h"
#include "tests/test_support.h"

namespace studyrun::transient {
namespace {

using studyrun::testing::Beam;
using studyrun::testing::PointMass;

constexpr double kLength = 12.04;         // the simple shaft's L [m]
constexpr double kQuarter = kLength / 4;  // b = L/4: contact 1; contact 2 at L - b
constexpr double kWhipTolerance = 0.01;   // the 1 %

// The paper's 7-mode simple shaft with a very stiff contact at L/4 and a
// second contact at `location` with contact 1's law and stator, C_r times
// `clearance_ratio`.
model::Model TwoContactShaft(double location = kLength - kQuarter, double clearance_ratio = 1) {
  model::Model m = testing::StiffContact(testing::SimpleShaft(7, kQuarter));
  model::ContactRecord r;
  r.location = location;
  r.radius = m.rotor.radius;
  r.clearance = m.contact.clearance * clearance_ratio;
  r.friction = m.contact.friction;
  r.stiffness = m.contact.stiffness;
  r.stator_mass = PointMass(m.stator).mass;
  r.stator_stiffness = PointMass(m.stator).stiffness;
  r.stator_damping = PointMass(m.stator).damping;
  m.more_contacts = {r};
  Beam(m.rotor).more_contact_locations = {location};  // as the model's builder sets it
  return m;
}

// The whip of the in-phase pair: with F_1 = F_2 = F each contact point moves
// by (alpha_11 + alpha_12) F, so the one-contact analysis of a rotor whose
// residues are Phi_i(b_1) (Phi_i(b_1) + Phi_i(b_2)) (2 Phi_i(b)^2 for the
// symmetric modes, 0 for the antisymmetric ones), with the same stator,
// gives the pair's whirl bands and whip.
double SymmetricWhipHz(const model::Model& m) {
  model::ModalRotor rotor = model::MakeModalRotor(m.rotor);
  for (size_t i = 0; i < rotor.modes.size(); ++i) {
    const double residue = rotor.ShapeAt(0, i) * (rotor.ShapeAt(0, i) + rotor.ShapeAt(1, i));
    rotor.modes[i].shape_at_contact = std::sqrt(std::max(0.0, residue));
  }
  rotor.more_contact_shapes.clear();
  const auto whirl = analytic::AnalyzeWhirl(analytic::Receptance(rotor, m.stator), m.contact.friction, 50);
  EXPECT_TRUE(whirl.whip_hz.has_value());
  return whirl.whip_hz.value_or(0);
}

TransientConfig WhipConfig() { return testing::TransientSettings(40); }  // whip builds up over ~30 s

TEST(SeveralContactsTransient, SymmetricPairStartedInPhaseWhipsAtTheSymmetricReceptanceWhip) {
  const model::Model m = TwoContactShaft();
  const double whip = SymmetricWhipHz(m);
  // Not the one-contact whip at L/4 (4.76 Hz, Table 1): the pair pins the rotor at two places.
  const double single = *analytic::AnalyzeWhirl(analytic::Receptance(model::MakeModalRotor(m.rotor), m.stator),
                                                m.contact.friction, 50)
                             .whip_hz;
  EXPECT_GT(std::abs(whip - single), 0.2 * single);
  const auto r = SimulateRun(m, WhipConfig(), 360);
  ASSERT_FALSE(r.failed) << r.error;
  ASSERT_EQ(r.contacts.size(), 2u);
  EXPECT_EQ(r.regime, Regime::kBackwardWhip);
  RecordProperty("symmetric_whip_hz", std::to_string(whip));
  RecordProperty("one_contact_whip_hz", std::to_string(single));
  RecordProperty("transient_whip_hz", std::to_string(-r.precession_hz));
  for (const auto& c : r.contacts) {
    EXPECT_EQ(c.regime, Regime::kBackwardWhip);
    EXPECT_NEAR(-c.precession_hz, whip, kWhipTolerance * whip);
    EXPECT_NEAR(-c.spectrum_backward_hz, whip, kWhipTolerance * whip);
    EXPECT_DOUBLE_EQ(c.contact_fraction, 1.0);
  }
  // In phase: the two contacts' precession and forces agree (the symmetry holds).
  EXPECT_NEAR(r.contacts[0].precession_hz, r.contacts[1].precession_hz, 1e-6 * whip);
  EXPECT_NEAR(r.contacts[0].mean_normal_force_n, r.contacts[1].mean_normal_force_n, 1e-6 * r.contacts[0].mean_normal_force_n);
  EXPECT_NEAR(r.contacts[0].slip_ratio, r.contacts[1].slip_ratio, 1e-6);
  // The run's row is its deciding contact's (the first, on a tie).
  EXPECT_EQ(r.deciding_contact, 0u);
  EXPECT_EQ(r.precession_hz, r.contacts[0].precession_hz);
}

TEST(SeveralContactsTransient, SymmetricPairKeepsBothContactPointsTogetherThroughout) {
  // The phase itself, step by step: Z_r(b_1) = Z_r(b_2) on the in-phase orbit
  // (the antisymmetric modes, forced by Phi_i(b) (F_1 - F_2), stay at rest).
  const model::Model m = TwoContactShaft();
  SpeedSchedule speed;
  speed.start_rad_s = 360 * kRpmToRadS;
  const RubSystem system(MakeRubModel(m, model::MakeModalRotor(m.rotor)), speed);
  ASSERT_EQ(system.contacts(), 2);
  IntegratorOptions options;
  options.relative_tolerance = 1e-6;
  options.absolute_scale = system.ErrorScale(1e-10);
  options.max_step = 1e-3;
  double worst = 0, reach = 0;
  auto observer = [&](const DenseStep&, const State& y) {
    const ContactState a = system.ContactAt(y, 0), b = system.ContactAt(y, 1);
    worst = std::max(worst, std::abs(a.rotor - b.rotor) / std::abs(a.rotor));
    reach = std::max(reach, a.distance / system.clearance());
    return std::string();
  };
  const auto out = IntegrateDormandPrince(system, system.InitialState(1.0005, -5), 0.0, 20.0, options, observer);
  ASSERT_TRUE(out.ok) << out.error;
  EXPECT_GT(reach, 1.0);      // it rubs
  EXPECT_LT(worst, 1e-6);     // at both contacts alike, to integration error
}

TEST(SeveralContactsTransient, UnequalRadiusToClearanceRunsAndEachContactIsClassified) {
  // Contact 2 at 3L/4 with twice the clearance (r / C_r = 1 against 2): no
  // common rolling orbit; each contact has its own outcome by the run's rules.
  const model::Model m = TwoContactShaft(kLength - kQuarter, 2.0);
  TransientConfig config = testing::TransientSettings(10);
  config.initial_impact_velocity = 0.5;  // m/s into the stator at contact 1
  for (double rpm : {180.0, 360.0}) {
    const auto r = SimulateRun(m, config, rpm);
    ASSERT_FALSE(r.failed) << r.error;
    ASSERT_EQ(r.contacts.size(), 2u);
    for (const auto& c : r.contacts) {
      EXPECT_GE(c.contact_fraction, 0.0);
      EXPECT_LE(c.contact_fraction, 1.0);
      EXPECT_GE(c.peak_normal_force_n, c.mean_normal_force_n);
      const Regime expected = c.contact_fraction > 0 ? ClassifyRegime(c.contact_fraction, c.precession_hz, c.slip_ratio)
                                                     : Regime::kNoContact;
      EXPECT_EQ(c.regime, expected) << rpm;
      EXPECT_EQ(std::isnan(c.precession_hz), c.regime == Regime::kNoContact);
    }
    EXPECT_EQ(r.deciding_contact, DecidingContact(r.contacts));
    EXPECT_EQ(r.regime, r.contacts[r.deciding_contact].regime);
    EXPECT_EQ(r.contact_fraction, r.contacts[r.deciding_contact].contact_fraction);
    EXPECT_EQ(r.peak_normal_force_n, r.contacts[r.deciding_contact].peak_normal_force_n);
  }
}

TEST(SeveralContactsTransient, EveryContactsOnsetAndSeparationEndsAStep) {
  // A bouncing start: a step across which a contact touches or lets go ends
  // just past it (the set of touching contacts is still the step's start set
  // 99 % in), at contact 2 as at contact 1, and both change many times. A
  // graze, where the contact point crosses the clearance almost tangentially,
  // can put the crossing of the re-integrated, cut step earlier than on the
  // step it was located on: that holds for one contact as much (the same
  // count with contact 2 out of reach), so it is bounded, not excluded.
  for (double ratio : {1.2, 1000.0}) {  // contact 2 bounces too; never reached
    const model::Model m = TwoContactShaft(kLength - kQuarter, ratio);
    SpeedSchedule speed;
    speed.start_rad_s = 360 * kRpmToRadS;
    const RubModel rub = MakeRubModel(m, model::MakeModalRotor(m.rotor));
    const RubSystem system(rub, speed);
    const TransientConfig config = testing::TransientSettings(5);
    IntegratorOptions options;  // SimulateRun's
    options.relative_tolerance = config.relative_tolerance;
    options.absolute_scale = system.ErrorScale(config.absolute_tolerance);
    options.max_step = config.duration_s / EstimateRun(rub, config, 360).expected_steps;
    long changes[2] = {0, 0}, late[2] = {0, 0};
    State probe;
    auto observer = [&](const DenseStep& dense, const State& y) {
      dense.Eval(0.0, probe);
      const ContactSet start = system.InContact(probe), end = system.InContact(y);
      dense.Eval(0.99, probe);
      const ContactSet inside = system.InContact(probe);
      for (int k = 0; k < 2; ++k) {
        changes[k] += ((end ^ start) >> k) & 1u;
        late[k] += ((inside ^ start) >> k) & 1u;
      }
      return std::string();
    };
    const auto out =
        IntegrateDormandPrince(system, system.InitialState(1.0005, -5, 1.0), 0.0, config.duration_s, options, observer);
    ASSERT_TRUE(out.ok) << out.error;
    EXPECT_GT(changes[0], 100) << ratio;
    EXPECT_LE(late[0], changes[0] / 20) << ratio;
    EXPECT_GE(out.events, changes[0] + changes[1]) << ratio;
    if (ratio > 100) {
      EXPECT_EQ(changes[1], 0);
    } else {
      EXPECT_GT(changes[1], 100);
      EXPECT_LE(late[1], changes[1] / 20);
    }
  }
}

TEST(SeveralContactsTransient, TheRunsRegimeIsTheMostSevereContactsTheFirstOnATie) {
  auto with = [](std::vector<Regime> regimes) {
    std::vector<ContactRunResult> contacts;
    for (Regime g : regimes) contacts.push_back(ContactRunResult{g});
    return DecidingContact(contacts);
  };
  EXPECT_EQ(with({Regime::kPartialRub, Regime::kBackwardWhip}), 1u);  // whip at one seal, bouncing at the other
  EXPECT_EQ(with({Regime::kBackwardWhirl, Regime::kBackwardWhip}), 1u);
  EXPECT_EQ(with({Regime::kBackwardWhirl, Regime::kForwardRub}), 0u);
  EXPECT_EQ(with({Regime::kNoContact, Regime::kPartialRub, Regime::kForwardRub}), 2u);
  EXPECT_EQ(with({Regime::kBackwardWhip, Regime::kBackwardWhip}), 0u);
  EXPECT_EQ(with({Regime::kNoContact, Regime::kNoContact}), 0u);
}

TEST(SeveralContactsTransient, ALaterContactTheTransientCannotRunIsNamed) {
  model::Model m = TwoContactShaft();
  m.more_contacts[0].stator_mass = 0;  // Black's massless stator ...
  m.more_contacts[0].stator_damping = 0;  // ... without damping, slip friction
  const auto r = SimulateRun(m, testing::TransientSettings(1), 360);
  ASSERT_TRUE(r.failed);
  EXPECT_NE(r.error.find("contact 2 (model.contacts[1])"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("stator.damping > 0"), std::string::npos) << r.error;
  m.more_contacts[0].stator_damping = 216;  // the damped massless stator runs
  const auto ok = SimulateRun(m, testing::TransientSettings(2), 360);
  EXPECT_FALSE(ok.failed) << ok.error;
  EXPECT_EQ(ok.contacts.size(), 2u);
}

}  // namespace
}  // namespace studyrun::transient
