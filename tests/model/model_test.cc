// Building the typed model from a parameter set: every rule that spans
// several parameters is checked, and named.
#include "engine/model/model.h"

#include <gtest/gtest.h>

namespace studyrun::model {
namespace {

ParameterSet Beam() {
  ParameterSet v = DefaultParameters();
  auto set = [&](const char* path, ParameterValue x) { v[ParameterIndex(path)] = std::move(x); };
  set("rotor.type", std::string("uniform_beam"));
  set("rotor.length", 12.04);
  set("rotor.diameter", 0.1778);
  set("rotor.density", 7833.0);
  set("rotor.youngs_modulus", 2.068e11);
  set("rotor.modes", 3.0);
  set("rotor.contact_location", 6.02);
  set("rotor.radius", 0.0889);
  set("stator.mass", 139.0);
  set("stator.stiffness", 3.361e6);
  set("contact.clearance", 0.04445);
  set("contact.friction", 0.25);
  return v;
}

std::string FirstIssue(const ParameterSet& v) {
  const auto issues = ValidateParameters(v);
  if (issues.empty()) return "";
  return std::string(ModelParameters()[issues.front().parameter].path) + ": " + issues.front().message;
}

TEST(Model, AValidBeamBuildsWithItsDefaults) {
  const Model m = BuildModel(Beam());
  const auto* beam = m.rotor.As<UniformBeamRotor>();
  ASSERT_NE(beam, nullptr);
  EXPECT_EQ(beam->damping_ratio, std::vector<double>(3, 0.0));
  EXPECT_EQ(beam->imbalance_location, 6.02);  // defaults to the contact location
  EXPECT_EQ(m.contact.stiffness, 1e9);
  EXPECT_EQ(m.contact.law, ContactLaw::kLinear);
}

TEST(SealStator, ARingHasItsMassAndIsRefusedWithout) {
  auto v = Beam();
  v[ParameterIndex("stator.type")] = std::string("seal");
  EXPECT_EQ(FirstIssue(v), "");
  const Model m = BuildModel(v);
  ASSERT_NE(m.stator.As<SealStator>(), nullptr);
  EXPECT_EQ(m.stator.As<SealStator>()->mass, 139);
  v[ParameterIndex("stator.mass")] = 0.0;  // Black's massless stator is a point_mass, not a seal
  EXPECT_EQ(FirstIssue(v).rfind("stator.mass: a seal ring has its mass: must be > 0, got 0", 0), 0u) << FirstIssue(v);
  v[ParameterIndex("stator.type")] = std::string("point_mass");
  EXPECT_EQ(FirstIssue(v), "");
}

TEST(Model, CrossParameterRulesAreNamed) {
  auto v = Beam();
  v[ParameterIndex("rotor.contact_location")] = 13.0;
  EXPECT_EQ(FirstIssue(v), "rotor.contact_location: must lie on the rotor, 0 < b < length (12.04), got 13");
  v = Beam();
  v[ParameterIndex("rotor.inner_diameter")] = 0.2;
  EXPECT_EQ(FirstIssue(v), "rotor.inner_diameter: must be < rotor.diameter (0.1778), got 0.2");
  v = Beam();
  v[ParameterIndex("rotor.damping_ratio")] = std::vector<double>{0.01, 0.02};
  EXPECT_EQ(FirstIssue(v), "rotor.damping_ratio: a list must have one value per mode: rotor.modes = 3, list has 2");
  v = Beam();
  v[ParameterIndex("rotor.damping_ratio")] = 1.0;
  EXPECT_EQ(FirstIssue(v), "rotor.damping_ratio: must be in [0, 1), got 1");
  v = Beam();
  v[ParameterIndex("rotor.mass")] = 10.0;
  EXPECT_EQ(FirstIssue(v), "rotor.mass: applies to rotor type jeffcott, not uniform_beam");
}

TEST(Model, BuildingAnInvalidSetThrowsNamingTheKey) {
  auto v = Beam();
  v[ParameterIndex("stator.stiffness")] = -1.0;
  try {
    BuildModel(v);
    FAIL() << "accepted a negative stiffness";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "model.stator.stiffness: must be > 0, got -1");
  }
}

}  // namespace
}  // namespace studyrun::model
