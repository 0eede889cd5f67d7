// The one stator description both analyses read (issue 20): each stator
// type's degrees of freedom, springs and contact, its two special forms, and
// the two readers agreeing on it: the transient's steady orbit under a
// rotating force is the analytic receptance beta(w) times that force.
#include "engine/model/stator_description.h"

#include <cmath>
#include <complex>
#include <limits>

#include <gtest/gtest.h>

#include "engine/analytic/stator_receptance.h"
#include "engine/common/units.h"
#include "engine/transient/stator_dynamics.h"

namespace studyrun::model {
namespace {

using Form = StatorDescription::Form;
using Complex = std::complex<double>;

Stator Nested(std::vector<StatorLayer> layers) { return NestedStator{std::move(layers)}; }

Stator Modal(std::vector<StatorMode> modes) { return ModalStator{std::move(modes)}; }

TEST(SealStator, IsOneDegreeOfFreedomTheRingOnItsMount) {
  const double ms = 12, ks = 4e7, cs = 900;
  const auto d = DescribeStator(SealStator{ms, ks, cs});
  EXPECT_EQ(d.form, Form::kDynamic);
  ASSERT_EQ(d.dofs(), 1);
  EXPECT_EQ(d.masses[0], ms);
  ASSERT_EQ(d.springs.size(), 1u);
  EXPECT_EQ(d.springs[0].to, StatorSpring::kGround);
  EXPECT_EQ(d.static_stiffness, ks);
  ASSERT_EQ(d.resonances.size(), 1u);
  EXPECT_DOUBLE_EQ(d.resonances[0].frequency, std::sqrt(ks / ms));
  EXPECT_DOUBLE_EQ(d.resonances[0].damping_ratio, cs / (2 * std::sqrt(ks * ms)));
}

TEST(StatorDescription, EachTypeIsItsDegreesOfFreedomOrASpecialForm) {
  const auto point = DescribeStator(MakePointMassStator(139, 3.361e6, 216));
  EXPECT_EQ(point.form, Form::kDynamic);
  EXPECT_TRUE(point.lumped);
  ASSERT_EQ(point.dofs(), 1);
  EXPECT_EQ(point.springs[0].to, StatorSpring::kGround);
  EXPECT_EQ(point.static_stiffness, 3.361e6);

  const auto massless = DescribeStator(MakePointMassStator(0, 3.361e6, 216));
  EXPECT_EQ(massless.form, Form::kMassless);  // Black's Eq. (13): no degree of freedom of its own
  EXPECT_EQ(massless.dofs(), 0);
  EXPECT_TRUE(massless.resonances.empty());

  const auto series = DescribeStator(MakeRotorOnlyStator(3.361e6));
  EXPECT_EQ(series.form, Form::kSeriesSpring);  // Yu et al.'s Eq. (17)
  EXPECT_EQ(series.stiffness, 3.361e6);
  EXPECT_TRUE(std::isinf(series.static_stiffness));

  const auto modal = DescribeStator(Modal({{30, 100, 0.02}, {80, 40, 0.05}}));
  ASSERT_EQ(modal.dofs(), 2);
  EXPECT_EQ(modal.contact, (std::vector<double>{1, 1}));  // every mode driven by the contact
  EXPECT_NEAR(modal.springs[1].stiffness, 40 * std::pow(kTwoPi * 80, 2), 1e-6);
  EXPECT_NEAR(1 / modal.static_stiffness, 1 / (100 * std::pow(kTwoPi * 30, 2)) + 1 / (40 * std::pow(kTwoPi * 80, 2)), 1e-18);

  const auto nested = DescribeStator(Nested({{139, 3.361e6, 216}, {400, 8e6, 100}}));
  ASSERT_EQ(nested.dofs(), 2);
  EXPECT_TRUE(nested.chain);
  EXPECT_EQ(nested.springs[0].to, 1);
  EXPECT_EQ(nested.springs[1].to, StatorSpring::kGround);
  EXPECT_EQ(nested.contact, (std::vector<double>{1, 0}));  // the contact on the first layer
  EXPECT_TRUE(nested.terms.empty());                      // damped: beta by its recursion
  EXPECT_EQ(nested.resonances.size(), 2u);
}

TEST(StatorDescription, TheTransientsOrbitIsTheReceptanceTimesTheForce) {
  // Both analyses read one description: under f e^{j w t} the transient's
  // steady stator orbit Z_s = (K - w^2 M + j w C)^{-1} p f, p^T of it, equals
  // beta(w) f, whether beta comes from modal terms, a closed form or the
  // chain's continued fraction.
  const std::vector<Stator> stators = {MakePointMassStator(139, 3.361e6, 216), MakePointMassStator(0, 3.361e6, 216),
                                       Modal({{30, 100, 0.02}, {80, 40, 0.05}}),
                                       Nested({{139, 3.361e6, 216}, {400, 8e6, 100}, {90, 2e7, 0}}),
                                       Nested({{139, 3.361e6, 0}, {400, 8e6, 0}})};
  for (size_t k = 0; k < stators.size(); ++k) {
    const analytic::StatorReceptance beta(stators[k]);
    const transient::StatorDynamics dynamics(stators[k]);
    for (double w : {-250.0, -60.0, -3.0, 10.0, 150.0}) {
      double slots[4 * transient::kMaxStatorDofs] = {};
      const Complex f(2.0, -1.0);
      const Complex z = dynamics.Orbit(f, w, slots);
      const Complex expected = beta.At(w) * f;
      EXPECT_LT(std::abs(z - expected), 1e-10 * std::abs(expected)) << "stator " << k << " at " << w;
    }
  }
}

}  // namespace
}  // namespace studyrun::model
