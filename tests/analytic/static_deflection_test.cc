// Static deflection under gravity (analyses.static): a finite-element shaft
// on rigid bearings against the pinned beam's 5 q L^4 / (384 E I) at
// mid-span, its bearing loads summing to its weight (disks included), and
// the Jeffcott rotor's m g / k.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/analytic/static_deflection.h"
#include "engine/common/units.h"
#include "engine/model/paper_models.h"
#include "engine/model/model.h"
#include "tests/analytic/rotor_examples.h"

namespace studyrun::analytic {
namespace {

TEST(StaticDeflection, NothingWithoutGravity) {
  EXPECT_TRUE(EvaluateStatic({}, examples::TwoDiskRotor(10)).deflection.empty());
}

TEST(StaticDeflection, FiniteElementShaftOnRigidBearingsIsThePinnedBeam) {
  // The paper's simple shaft as 40 Euler-Bernoulli elements on 1e12 N/m bearings.
  const auto m = model::PaperSimpleShaftFe(1, 6.02, 40, model::BeamTheory::kEulerBernoulli);
  const auto r = EvaluateStatic({true}, m);
  const double d = 0.1778, l = 12.04;
  const double area = kPi / 4 * d * d, inertia = kPi / 64 * d * d * d * d;
  const double q = 7833 * area * kStandardGravity, ei = 2.068e11 * inertia;
  const double midspan = -5 * q * l * l * l * l / (384 * ei);
  bool found = false;
  for (const auto& p : r.deflection)
    if (std::abs(p.z - l / 2) < 1e-9) {
      EXPECT_NEAR(p.deflection_m, midspan, 1e-6 * std::abs(midspan));  // cubic elements: exact at nodes, up to the bearings' give
      found = true;
    }
  EXPECT_TRUE(found);
  ASSERT_EQ(r.bearing_loads.size(), 2u);
  for (const auto& b : r.bearing_loads) EXPECT_NEAR(b.load_n, q * l / 2, 1e-9 * q * l);
  // The closed form of the uniform beam model agrees.
  const auto beam = EvaluateStatic({true}, model::PaperSimpleShaft(1, 6.02));
  EXPECT_NEAR(beam.deflection[10].deflection_m, midspan, 1e-12 * std::abs(midspan));
  EXPECT_NEAR(beam.bearing_loads[0].load_n + beam.bearing_loads[1].load_n, q * l, 1e-9 * q * l);
}

TEST(StaticDeflection, BearingLoadsCarryTheWeightOfShaftAndDisks) {
  const auto m = examples::TwoDiskRotor(28);
  const auto r = EvaluateStatic({true}, m);
  const double shaft = 7810 * kPi / 4 * 0.01 * 0.01 * 0.56;
  const double weight = (shaft + 2 * 0.8) * kStandardGravity;
  ASSERT_EQ(r.bearing_loads.size(), 2u);
  EXPECT_NEAR(r.bearing_loads[0].load_n + r.bearing_loads[1].load_n, weight, 1e-9 * weight);
  // The disks sit symmetrically about mid-span (0.24 and 0.32 m): equal loads.
  EXPECT_NEAR(r.bearing_loads[0].load_n, r.bearing_loads[1].load_n, 1e-9 * weight);
  for (const auto& p : r.deflection) EXPECT_LT(p.deflection_m, 0);
}

// Moments about z = 0: R2 L = W_shaft L / 2 + sum W_disk z_disk (rigid bearings).
TEST(StaticDeflection, BearingLoadsBalanceTheMoments) {
  auto m = examples::TwoDiskRotor(28);
  model::FiniteElementRotor& fe = *m.rotor.As<model::FiniteElementRotor>();
  fe.disks[1].location = 0.46;
  for (auto& b : fe.bearings) b.stiffness = 1e12;
  const auto r = EvaluateStatic({true}, m);
  const double l = 0.56, shaft = 7810 * kPi / 4 * 0.01 * 0.01 * l * kStandardGravity, disk = 0.8 * kStandardGravity;
  const double r2 = (shaft * l / 2 + disk * 0.24 + disk * 0.46) / l;
  ASSERT_EQ(r.bearing_loads.size(), 2u);
  EXPECT_NEAR(r.bearing_loads[1].load_n, r2, 1e-6 * r2);
  EXPECT_NEAR(r.bearing_loads[0].load_n, shaft + 2 * disk - r2, 1e-6 * r2);
}

TEST(StaticDeflection, JeffcottSagsByItsWeightOverItsStiffness) {
  const auto r = EvaluateStatic({true}, examples::Jeffcott(1171, 2.832e5, 182));
  ASSERT_EQ(r.deflection.size(), 1u);
  EXPECT_NEAR(r.deflection[0].deflection_m, -1171 * kStandardGravity / 2.832e5, 1e-15);
  EXPECT_NEAR(r.bearing_loads[0].load_n, 1171 * kStandardGravity, 1e-9);
}

}  // namespace
}  // namespace studyrun::analytic

namespace studyrun::analytic {
namespace {

// The two-plane model (anisotropic bearings, pedestals): gravity along -y
// meets kyy alone where there are no cross terms, so the sag is the rotor's
// on isotropic kyy bearings; a pedestal adds its spring in series, and the
// loads of a two-bearing rotor (statically determinate) do not change.
TEST(StaticDeflection, TwoPlaneSagIsTheOnePlaneSagOfKyyAndAPedestalAddsItsSpring) {
  model::Model iso = examples::TwoDiskRotor(20);
  model::Model aniso = iso, pedestal = iso;
  for (auto& b : aniso.rotor.As<model::FiniteElementRotor>()->bearings) b = {b.location, 0, 0, 9e6, 0, 0, 2e6};
  const auto one = EvaluateStatic({true}, iso), two = EvaluateStatic({true}, aniso);
  ASSERT_EQ(one.deflection.size(), two.deflection.size());
  for (size_t i = 0; i < one.deflection.size(); ++i)
    EXPECT_NEAR(two.deflection[i].deflection_m, one.deflection[i].deflection_m, 1e-9 * std::abs(one.deflection[i].deflection_m)) << i;
  for (size_t b = 0; b < 2; ++b) EXPECT_NEAR(two.bearing_loads[b].load_n, one.bearing_loads[b].load_n, 1e-9 * one.bearing_loads[b].load_n);
  auto& fe = *pedestal.rotor.As<model::FiniteElementRotor>();
  fe.bearings[0].pedestal_mass = 3;
  fe.bearings[0].pedestal_stiffness = 4e6;
  const auto p = EvaluateStatic({true}, pedestal);
  ASSERT_EQ(p.bearing_loads.size(), 2u);
  for (size_t b = 0; b < 2; ++b) EXPECT_NEAR(p.bearing_loads[b].load_n, one.bearing_loads[b].load_n, 1e-9 * one.bearing_loads[b].load_n);
  // At the bearing: the shaft sits on 2e6 N/m on top of the pedestal's 4e6 N/m, which also carries its own 3 kg.
  const double load = one.bearing_loads[0].load_n;
  EXPECT_NEAR(p.deflection[0].deflection_m, -(load / 2e6 + (load + 3 * kStandardGravity) / 4e6), 1e-9 * load / 2e6);
}

}  // namespace
}  // namespace studyrun::analytic
