// The normal-force laws on their own: linear and Hunt-Crossley against a
// massive stator, and both in series with the spring of a rotor-only stator (Yu et al.).
#include "engine/transient/contact_law.h"

#include <cmath>

#include <gtest/gtest.h>

namespace studyrun::transient {
namespace {

model::Contact Contact(model::ContactLaw law, double k, double c, double exponent = 1.5) {
  model::Contact contact;
  contact.law = law;
  contact.stiffness = k;
  contact.damping = c;
  contact.exponent = exponent;
  return contact;
}

const model::Stator kMassive = model::MakePointMassStator(139, 3.361e6, 216);
const model::Stator kRotorOnly = model::MakeRotorOnlyStator(3.361e6);

TEST(ContactLaw, LinearIsStiffnessTimesPenetrationPlusDamping) {
  const ContactLaw law(Contact(model::ContactLaw::kLinear, 1e8, 2e3), kMassive);
  EXPECT_EQ(law.NormalForce(-1e-6, 5.0), 0);  // no contact, whatever the rate
  EXPECT_EQ(law.NormalForce(0, 5.0), 0);
  EXPECT_DOUBLE_EQ(law.NormalForce(1e-5, 0.01), 1e8 * 1e-5 + 2e3 * 0.01);
  EXPECT_EQ(law.NormalForce(1e-5, -10.0), 0);  // separating fast: a contact never pulls
}

TEST(ContactLaw, HuntCrossleyDampingScalesWithThePenetrationPower) {
  const double k = 1e10, c = 5e8, m = 1.5, d = 2e-5, rate = 0.02;
  const ContactLaw law(Contact(model::ContactLaw::kHuntCrossley, k, c, m), kMassive);
  EXPECT_DOUBLE_EQ(law.NormalForce(d, rate), k * std::pow(d, m) + c * std::pow(d, m) * rate);
  EXPECT_DOUBLE_EQ(law.NormalForce(d, 0) / law.NormalForce(d / 2, 0), std::pow(2.0, m));
}

TEST(ContactLaw, ARotorOnlyStatorPutsItsSpringInSeriesWithTheLinearContact) {
  const double k = 1e8, ks = kRotorOnly.As<model::RotorOnlyStator>()->stiffness;
  const ContactLaw law(Contact(model::ContactLaw::kLinear, k, 0), kRotorOnly);
  EXPECT_DOUBLE_EQ(law.NormalForce(1e-4, 0), ks * k / (ks + k) * 1e-4);
}

TEST(ContactLaw, ARotorOnlyStatorInSeriesWithHuntCrossleyBalancesBothSprings) {
  // k_s x = k_NL (delta - x)^m: solve it here by bisection, independently.
  const double k = 1e10, m = 1.5, ks = kRotorOnly.As<model::RotorOnlyStator>()->stiffness;
  const ContactLaw law(Contact(model::ContactLaw::kHuntCrossley, k, 0, m), kRotorOnly);
  for (double delta : {1e-7, 1e-5, 1e-3, 1e-1}) {
    double lo = 0, hi = delta;
    for (int i = 0; i < 200; ++i) {
      const double x = 0.5 * (lo + hi);
      (ks * x > k * std::pow(delta - x, m) ? hi : lo) = x;
    }
    const double expected = ks * 0.5 * (lo + hi);
    EXPECT_NEAR(law.NormalForce(delta, 0), expected, 1e-10 * expected) << delta;
    EXPECT_LT(law.NormalForce(delta, 0), ks * delta);  // softer than the stator alone
  }
}

}  // namespace
}  // namespace studyrun::transient
